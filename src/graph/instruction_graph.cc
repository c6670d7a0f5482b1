#include "graph/instruction_graph.h"

#include <algorithm>

namespace ifl::graph {

std::optional<std::size_t> InstructionGraph::IndexOf(std::string_view id) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].id == id) return i;
  }
  return std::nullopt;
}

const Node* InstructionGraph::Find(std::string_view id) const {
  const auto index = IndexOf(id);
  return index ? &nodes_[*index] : nullptr;
}

bool InstructionGraph::SetOutput(std::string_view id, std::string output, Json payload) {
  const auto index = IndexOf(id);
  if (!index) return false;
  Node& node = nodes_[*index];
  if (node.IsPlanning()) node.subgoal = output;
  node.output = std::move(output);
  node.payload = std::move(payload);
  return true;
}

std::vector<const Node*> InstructionGraph::PlanningNodes() const {
  std::vector<const Node*> out;
  for (const Node& n : nodes_) {
    if (n.IsPlanning()) out.push_back(&n);
  }
  return out;
}

std::vector<const Node*> InstructionGraph::ReasoningNodes() const {
  std::vector<const Node*> out;
  for (const Node& n : nodes_) {
    if (!n.IsPlanning()) out.push_back(&n);
  }
  return out;
}

std::vector<Subgoal> InstructionGraph::Subgoals() const {
  std::vector<Subgoal> out;
  int k = 0;
  for (const Node& n : nodes_) {
    if (n.IsPlanning()) out.push_back(Subgoal{++k, n.id, n.subgoal});
  }
  return out;
}

std::vector<Edge> InstructionGraph::Edges() const {
  std::vector<Edge> out;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    for (const InputRef& ref : inputs_[i]) {
      Edge e;
      e.from = ref.kind == InputRef::Kind::kNode ? nodes_[ref.node].id
                                                 : std::string(ToString(ref.source));
      e.to = nodes_[i].id;
      if (ref.written != e.from) e.label = ref.written;
      out.push_back(std::move(e));
    }
  }
  return out;
}

std::vector<std::size_t> InstructionGraph::TopologicalOrder() const { return topological_; }

std::vector<const Node*> InstructionGraph::ReasoningContext(std::string_view id) const {
  const auto start = IndexOf(id);
  if (!start) return {};
  std::vector<bool> upstream(nodes_.size(), false);
  std::vector<std::size_t> stack = {*start};
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    for (const InputRef& ref : inputs_[i]) {
      // follow reasoning nodes only: an earlier planning step's context is not this one's
      if (ref.kind == InputRef::Kind::kNode && !upstream[ref.node] &&
          !nodes_[ref.node].IsPlanning()) {
        upstream[ref.node] = true;
        stack.push_back(ref.node);
      }
    }
  }
  std::vector<const Node*> out;
  for (std::size_t i : topological_) {
    if (upstream[i] && !nodes_[i].IsPlanning()) out.push_back(&nodes_[i]);
  }
  return out;
}

}  // namespace ifl::graph
