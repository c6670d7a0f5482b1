ifl_add_test(NAME methods_loop_test
  SRCS loop_test.cc ${PROJECT_SOURCE_DIR}/tests/support/scripted_provider.cc
  DEPS ifl::methods)
target_include_directories(methods_loop_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(methods_loop_test instructflow-worker)
