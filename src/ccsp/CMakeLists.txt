ifl_add_module(NAME ccsp
  SRCS batch_sizer.cc ccsp_result.cc ccsp_solver.cc ccsp_statistics.cc gaussian_strategy.cc
       guided_strategy.cc outcome_aggregator.cc parameter_sampling.cc rejection_strategy.cc task_problem.cc
       ur5e_reach.cc violation_mode.cc
  MODULES core sim domains program constraints
  LIBS Threads::Threads)
