ifl_add_test(NAME ccsp_test
  SRCS fake_world.cc ccsp_solver_test.cc gaussian_strategy_test.cc parameter_sampling_test.cc
       violation_mode_test.cc
  DEPS ifl::ccsp)
