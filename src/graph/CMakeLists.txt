ifl_add_module(NAME graph
  SRCS node_type.cc instruction_graph.cc graph_builder.cc graph_json.cc graph_dot.cc graph_diff.cc
  MODULES core)
