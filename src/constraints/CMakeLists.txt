ifl_add_module(NAME constraints
  SRCS constraint.cc parser.cc printer.cc vocabulary.cc constraint_reply.cc evaluator.cc
       plan_view.cc parameter_bounds.cc
  MODULES core)
