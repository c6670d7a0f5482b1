# Runs the built instructflow binary (found through IFL_BUILD_DIR, set by ifl_add_test).
ifl_add_test(NAME cli_scene_check_test
  SRCS cli_scene_check_test.cc
  DEPS ifl::domains)
add_dependencies(cli_scene_check_test instructflow)
# `instructflow solve` end to end (the binary starts instructflow-worker processes).
ifl_add_test(NAME cli_solve_test
  SRCS cli_solve_test.cc
  DEPS ifl::core)
target_compile_definitions(cli_solve_test PRIVATE IFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_solve_test instructflow instructflow-worker)

ifl_add_test(NAME cli_bench_report_test
  SRCS cli_bench_report_test.cc
  DEPS ifl::eval)
add_dependencies(cli_bench_report_test instructflow)
# `instructflow bench` runs real episodes (sandbox workers) against a fixture model.
ifl_add_test(NAME cli_bench_run_test
  SRCS cli_bench_run_test.cc
  DEPS ifl::eval)
add_dependencies(cli_bench_run_test instructflow instructflow-worker)
# `demo` options against the recorded ones, the drawing twin default of every command.
ifl_add_test(NAME cli_options_test
  SRCS cli_options_test.cc
  DEPS ifl::eval)
add_dependencies(cli_options_test instructflow instructflow-worker)
foreach(t cli_scene_check_test cli_solve_test cli_bench_report_test cli_bench_run_test
          cli_options_test)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endforeach()
# Own goals and task files end to end (docs/own-tasks.md).
ifl_add_test(NAME cli_goals_test
  SRCS cli_goals_test.cc
  DEPS ifl::core)
add_dependencies(cli_goals_test instructflow instructflow-worker)
target_include_directories(cli_goals_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# `bench submit --slurm` / `bench status` against a private Slurm cluster the test starts
# (skipped where slurm-wlm and munge are not installed).
ifl_add_test(NAME cli_bench_slurm_test
  SRCS cli_bench_slurm_test.cc
  DEPS ifl::eval)
add_dependencies(cli_bench_slurm_test instructflow instructflow-worker)
target_include_directories(cli_bench_slurm_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
