ifl_add_test(NAME program_test
  SRCS
    code_extraction_test.cc
    ground_batch_test.cc
    worker_reply_test.cc
    runtime_test.cc
    bad_program_test.cc
    hostile_test.cc
    zygote_test.cc
    worker_start_test.cc
    drawing_program_test.cc
  DEPS ifl::program ifl::domains ifl_test_support
  NEEDS instructflow-worker)
