# One binary for the domains module: blocks, drawing (drawing/) and YCB (ycb/).
ifl_add_test(NAME domains_test
  SRCS
    blocks_scene_test.cc
    blocks_goal_test.cc
    task_instance_test.cc
    drawing/drawing_twin_test.cc
    drawing/embodied_drawing_twin_test.cc
    drawing/goal_check_test.cc
    drawing/geometry_test.cc
    drawing/scene_generator_test.cc
    drawing/turtle_state_test.cc
    ycb/ycb_objects_test.cc
    ycb/ycb_scene_test.cc
    ycb/ycb_twin_test.cc
    ycb/ycb_goal_test.cc
    ycb/ycb_program_api_test.cc
    twin_fidelity_test.cc
    traps_test.cc
  DEPS ifl::domains
  DEFINES IFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
