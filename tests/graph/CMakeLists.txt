ifl_add_test(NAME graph_test
  SRCS graph_json_test.cc graph_tools_test.cc
  DEPS ifl::graph)
