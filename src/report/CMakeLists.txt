ifl_add_module(NAME report
  SRCS labels.cc paper_tables.cc table_format.cc
  MODULES core eval)
