ifl_add_test(NAME core_test
  SRCS rng_test.cc pose_test.cc json_test.cc json_candidates_test.cc action_test.cc error_test.cc
       concurrency_limit_test.cc terminal_text_test.cc bounded_read_test.cc sha256_test.cc
  DEPS ifl::core)
