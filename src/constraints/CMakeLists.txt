ifl_add_module(NAME constraints
  SRCS constraint.cc parser.cc printer.cc vocabulary.cc constraint_reply.cc evaluator.cc
  MODULES core)
