ifl_add_test(NAME report_test
  SRCS paper_tables_test.cc episode_html_test.cc browser_test.cc
  DEPS ifl::report ifl::render ifl::llm)
