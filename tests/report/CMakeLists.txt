ifl_add_test(NAME report_test SRCS paper_tables_test.cc DEPS ifl::report)
