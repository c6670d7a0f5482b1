# The child process of the kill test: runs a fake grid into a store until it is killed.
add_executable(eval_store_writer store_writer_main.cc)
target_link_libraries(eval_store_writer PRIVATE ifl_build_flags ifl::eval)
ifl_use_pch(eval_store_writer lib)

ifl_add_test(NAME eval_test
  SRCS
    episode_summary_test.cc
    store_configuration_test.cc
    grid_test.cc
    metrics_test.cc
    noise_test.cc
    progress_bar_test.cc
    results_store_test.cc
    runner_test.cc
    kill_resume_test.cc
  DEPS ifl::eval
  DEFINES IFL_STORE_WRITER="$<TARGET_FILE:eval_store_writer>"
  NEEDS eval_store_writer)
