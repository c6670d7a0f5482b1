// The instruction graph G_t = (V_plan ∪ V_reason, E) of one planning round (paper §3.2): typed
// nodes with an id, inputs, an output text and a structured payload; edges come from inputs.
// Planning nodes keep their listed order, which is the plan order (`# Subgoal k`). Built and
// validated only by GraphBuilder (graph_builder.h), so every graph value is well formed.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/json.h"
#include "graph/node_type.h"

namespace ifl::graph {

struct Node {
  std::string id;
  NodeType type = NodeType::kAction;
  std::vector<std::string> inputs;  // as written: "goal", "n2", "spatial_relation_graph"
  std::string output;               // text; for a structured output its compact JSON
  Json payload;                     // the structured output (object/array), or null
  std::string subgoal;              // planning nodes: the subgoal; reasoning nodes: optional
  Json extra;                       // other fields of the node's JSON, kept (object or null)

  bool IsPlanning() const { return type == NodeType::kAction; }
  bool operator==(const Node&) const = default;
};

// What one input of a node refers to.
struct InputRef {
  enum class Kind { kSource, kNode };
  Kind kind = Kind::kSource;
  Source source = Source::kGoal;  // kSource
  std::size_t node = 0;           // kNode: index into nodes()
  std::string written;            // the input as written

  bool operator==(const InputRef&) const = default;
};

// One edge: from a source ("goal", "initial_state", "symbolic_constraint") or node id to a node.
struct Edge {
  std::string from;
  std::string to;
  std::string label;  // the input as written, when it differs from `from`

  bool operator==(const Edge&) const = default;
};

// A planning node in plan order: k is 1-based (`# Subgoal k`).
struct Subgoal {
  int k = 0;
  std::string node_id;
  std::string text;
};

class InstructionGraph {
 public:
  InstructionGraph() = default;

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<InputRef>& inputs_of(std::size_t node_index) const {
    return inputs_[node_index];
  }
  std::size_t size() const { return nodes_.size(); }
  bool empty() const { return nodes_.empty(); }

  const Node* Find(std::string_view id) const;
  std::optional<std::size_t> IndexOf(std::string_view id) const;

  std::vector<const Node*> PlanningNodes() const;   // plan order
  std::vector<const Node*> ReasoningNodes() const;  // listed order
  std::vector<Subgoal> Subgoals() const;            // planning nodes, k = 1, 2, ...
  std::vector<Edge> Edges() const;                  // in node order, then input order

  // Node indices in an order where every node follows its inputs (listed order when inputs
  // only point back).
  std::vector<std::size_t> TopologicalOrder() const;
  // The reasoning nodes a node depends on, directly or through other reasoning nodes (not
  // through earlier planning nodes), in topological order: the fragments Encode(...) of eq. (3)
  // combines with a planning node's subgoal.
  std::vector<const Node*> ReasoningContext(std::string_view id) const;

  // Replaces a node's output, e.g. with a spatial relation graph computed exactly from the
  // state in place of the model's placeholder; for a planning node the subgoal too. Inputs stay
  // resolved as built. Returns false if no node has that id.
  bool SetOutput(std::string_view id, std::string output, Json payload = nullptr);

  bool operator==(const InstructionGraph& other) const { return nodes_ == other.nodes_; }

 private:
  friend class GraphBuilder;
  std::vector<Node> nodes_;
  std::vector<std::vector<InputRef>> inputs_;  // resolved, parallel to nodes_
  std::vector<std::size_t> topological_;
};

}  // namespace ifl::graph
