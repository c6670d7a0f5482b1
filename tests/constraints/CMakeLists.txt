ifl_add_test(NAME constraints_test
  SRCS parser_test.cc vocabulary_test.cc reply_test.cc evaluator_test.cc plan_evaluator_test.cc
  DEPS ifl::constraints)
