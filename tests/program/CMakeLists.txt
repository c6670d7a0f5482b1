ifl_add_test(NAME program_runtime_test
  SRCS code_extraction_test.cc runtime_test.cc hostile_test.cc zygote_test.cc worker_start_test.cc
    test_scene.cc
  DEPS ifl::program ifl::domains)
add_dependencies(program_runtime_test instructflow-worker)
ifl_add_test(NAME program_drawing_api_test
  SRCS drawing_program_test.cc test_scene.cc
  DEPS ifl::program ifl::domains)
add_dependencies(program_drawing_api_test instructflow-worker)
