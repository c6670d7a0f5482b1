// The node types of an instruction graph and their registry (paper §3.2 and Appendix A.2.1):
// planning nodes (`action`) and the five reasoning types, each with a description, the inputs
// it takes and the output it produces. The planner prompt's node-type section is generated here.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace ifl::graph {

enum class NodeType {
  kAction,           // planning node: a subgoal for the code generator
  kSpatialRelation,  // T_spatial: S -> Rel(Objects, Adjacency)
  kObjectDensity,    // T_density: S -> Rel(Objects, Density)
  kObjectSelection,  // T_select: (G, S, Φ) -> Select(Objects)
  kPlanLogic,        // T_plan: (G, S, Φ) -> Order(Actions)
  kParameterRange,   // T_param: (G, Φ) -> Refine(ParamDomain)
};

struct NodeTypeInfo {
  NodeType type;
  std::string_view name;   // the type string in JSON: "spatial_relation_reasoning_node"
  std::string_view title;  // "spatial relation reasoning"
  bool reasoning;
  std::string_view signature;  // "S -> Rel(Objects, Adjacency)"
  std::string_view description;
  std::span<const std::string_view> inputs;          // as in the paper's schema
  std::string_view output;                           // the name of what it produces
  std::span<const std::string_view> output_aliases;  // other spellings of that name
};

std::span<const NodeTypeInfo> NodeTypes();  // in NodeType order
const NodeTypeInfo& Info(NodeType type);
std::string_view ToString(NodeType type);  // the canonical type string

// A type string as a model may write it. `exact` is false when the spelling was normalised
// (case, separators, a near-miss such as "sptial_relation_reasoning_node" or a short form such
// as "parameter_range").
struct TypeMatch {
  NodeType type;
  bool exact;
};
std::optional<TypeMatch> ResolveNodeType(std::string_view written);

// The graph-level sources a node may read: goal, initial_state, symbolic_constraint.
enum class Source { kGoal, kInitialState, kSymbolicConstraint };
std::string_view ToString(Source source);
// Accepts the canonical names and common variants ("state", "task_goal", "constraints");
// `exact` as for types.
struct SourceMatch {
  Source source;
  bool exact;
};
std::optional<SourceMatch> ResolveSource(std::string_view written);

// Prompt text describing the node types: the JSON schema of each, its inputs, output and
// purpose. With `reasoning = false` only the planning node (for the construction prompt).
std::string RenderNodeTypesForPrompt(bool reasoning = true);

}  // namespace ifl::graph
