// The difference between the instruction graphs of two rounds: nodes added, changed (with the
// fields that changed) and removed, whether the plan order changed, and which subgoals the
// code generator must rewrite. Nodes are matched by content first (so a renumbered but
// otherwise identical node is a change of id, not a removal plus an addition), then by id.
#pragma once

#include <string>
#include <vector>

#include "graph/instruction_graph.h"

namespace ifl::graph {

struct NodeChange {
  Node before;
  Node after;
  std::vector<std::string> fields;  // of "id", "inputs", "output", "subgoal", "payload", "extra"
};

struct GraphDiff {
  std::vector<Node> added;    // in the order of the new graph
  std::vector<Node> removed;  // in the order of the old graph
  std::vector<NodeChange> changed;
  bool plan_order_changed = false;
  std::vector<std::string> plan_before;  // planning node ids in plan order
  std::vector<std::string> plan_after;
  // Subgoal numbers k (1-based, in the new graph) whose planning node was added or whose
  // subgoal text changed: the `# Subgoal k` blocks to rewrite.
  std::vector<int> rewritten_subgoals;

  bool empty() const { return added.empty() && removed.empty() && changed.empty(); }
  // One line per node: "+ n3 spatial_relation_reasoning_node: ...", "~ n2 action: subgoal
  // \"Pick object_4\" -> \"Pick object_6\"", "- n1 action: ...", then the plan order if it
  // changed. "no changes" when empty.
  std::string ToText() const;
};

GraphDiff Diff(const InstructionGraph& before, const InstructionGraph& after);

}  // namespace ifl::graph
