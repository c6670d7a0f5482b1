// Graphviz DOT export of an instruction graph: the sources (goal, initial_state,
// symbolic_constraint) as notes, planning nodes as boxes, reasoning nodes as filled ellipses,
// one edge per input, and dotted plan-order edges between consecutive planning nodes.
#pragma once

#include <string>

#include "graph/instruction_graph.h"

namespace ifl::graph {

struct DotOptions {
  std::size_t max_label_chars = 60;  // longer outputs are cut with "..."
  bool plan_order_edges = true;
};

std::string ToDot(const InstructionGraph& graph, const DotOptions& options = {});

}  // namespace ifl::graph
