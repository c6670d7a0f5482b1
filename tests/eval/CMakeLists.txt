ifl_add_test(NAME eval_test
  SRCS episode_summary_test.cc grid_test.cc metrics_test.cc noise_test.cc progress_bar_test.cc
       results_store_test.cc runner_test.cc
  DEPS ifl::eval)

# The child process of the kill test: runs a fake grid into a store until it is killed.
add_executable(eval_store_writer store_writer_main.cc)
target_link_libraries(eval_store_writer PRIVATE ifl_build_flags ifl::eval)

ifl_add_test(NAME eval_kill_test SRCS kill_resume_test.cc DEPS ifl::eval)
add_dependencies(eval_kill_test eval_store_writer)
target_include_directories(eval_kill_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(eval_kill_test PRIVATE
  IFL_STORE_WRITER="$<TARGET_FILE:eval_store_writer>")
