ifl_add_test(NAME agents_test
  SRCS
    prompt_library_test.cc
    spatial_reasoning_test.cc
    program_diff_test.cc
    agent_reask_test.cc
    failure_diagnostics_test.cc
    baseline_roles_test.cc
    ${PROJECT_SOURCE_DIR}/tests/support/scripted_provider.cc
  DEPS ifl::agents)
target_include_directories(agents_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
