ifl_add_test(NAME agents_test
  SRCS
    prompt_library_test.cc
    spatial_reasoning_test.cc
    program_diff_test.cc
    agent_reask_test.cc
    failure_diagnostics_test.cc
    baseline_roles_test.cc
  DEPS ifl::agents ifl_test_support)
