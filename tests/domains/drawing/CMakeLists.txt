ifl_add_test(NAME domains_drawing_test
  SRCS
    drawing_twin_test.cc
    embodied_drawing_twin_test.cc
    goal_check_test.cc
    geometry_test.cc
    scene_generator_test.cc
    turtle_state_test.cc
  DEPS ifl::domains)
