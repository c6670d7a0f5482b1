# CCSP on fake worlds, and with the real Python runtime (instructflow-worker) on catalog task
# instances: blocks (the MuJoCo twin), drawing (planar and embodied) and YCB (GraspSampler
# draws by the YCB grasp sampler).
ifl_add_test(NAME ccsp_test
  SRCS
    batch_sizer_test.cc
    ccsp_solver_test.cc
    ccsp_stop_test.cc
    gaussian_strategy_test.cc
    guided_strategy_test.cc
    parameter_sampling_test.cc
    violation_mode_test.cc
    ccsp_integration_test.cc
    ccsp_drawing_test.cc
    ycb_ccsp_test.cc
    traps_ccsp_test.cc
    ur5e_reach_test.cc
  DEPS ifl::ccsp ifl::program ifl::domains ifl::sim ifl::constraints ifl_fake_world
       ifl_ycb_standins
  DEFINES IFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NEEDS instructflow-worker)
