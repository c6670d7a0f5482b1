ifl_add_test(NAME ccsp_test
  SRCS fake_world.cc ccsp_solver_test.cc gaussian_strategy_test.cc parameter_sampling_test.cc
       violation_mode_test.cc
  DEPS ifl::ccsp)
# CCSP with the real Python runtime (instructflow-worker) on catalog task instances: blocks
# (the MuJoCo twin) and drawing (the planar and embodied drawing twins).
ifl_add_test(NAME ccsp_integration_test
  SRCS ccsp_integration_test.cc ccsp_drawing_test.cc
  DEPS ifl::ccsp ifl::program ifl::domains ifl::sim)
target_compile_definitions(ccsp_integration_test PRIVATE IFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(ccsp_integration_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(ccsp_integration_test instructflow-worker)
# YCB programs (GraspSampler draws by the YCB grasp sampler) through the task instance layer.
ifl_add_test(NAME ccsp_ycb_test
  SRCS ycb_ccsp_test.cc
  DEPS ifl::ccsp ifl::program ifl::domains ifl::sim)
target_compile_definitions(ccsp_ycb_test PRIVATE IFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(ccsp_ycb_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(ccsp_ycb_test instructflow-worker)
