# Runs the built instructflow binary (found through IFL_BUILD_DIR, set by ifl_add_test):
# scene/check, `solve` end to end (the binary starts instructflow-worker processes), bench
# report, `bench` running real episodes (sandbox workers) against a fixture model, `demo`
# options against the recorded ones and the drawing twin default of every command,
# `bench submit --slurm` / `bench status` against a private Slurm cluster the test starts
# (skipped where slurm-wlm and munge are not installed), and own goals and task files end to
# end (docs/own-tasks.md).
ifl_add_test(NAME cli_test
  SRCS
    cli_scene_check_test.cc
    cli_solve_test.cc
    cli_bench_report_test.cc
    cli_bench_run_test.cc
    cli_options_test.cc
    cli_bench_slurm_test.cc
    cli_goals_test.cc
    cli_resume_test.cc
    cli_render_test.cc
  DEPS ifl::eval ifl::domains ifl::render
  DEFINES IFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NEEDS instructflow instructflow-worker
  # The CLI tests run real episodes (the longest tests of the suite): scheduled first.
  PROPERTIES COST 10)
