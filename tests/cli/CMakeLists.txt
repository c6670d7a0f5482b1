# Runs the built instructflow binary (found through IFL_BUILD_DIR, set by ifl_add_test).
ifl_add_test(NAME cli_scene_check_test
  SRCS cli_scene_check_test.cc
  DEPS ifl::domains)
add_dependencies(cli_scene_check_test instructflow)

ifl_add_test(NAME cli_bench_report_test
  SRCS cli_bench_report_test.cc
  DEPS ifl::eval)
add_dependencies(cli_bench_report_test instructflow)
