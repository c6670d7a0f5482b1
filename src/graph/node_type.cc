#include "graph/node_type.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace ifl::graph {
namespace {

constexpr std::string_view kActionInputs[] = {"goal", "initial_state"};
constexpr std::string_view kStateInputs[] = {"initial_state"};
constexpr std::string_view kSelectionInputs[] = {"goal", "spatial_relation_graph",
                                                 "object_density_map", "symbolic_constraint"};
constexpr std::string_view kLogicInputs[] = {"goal", "manipulated_objects", "symbolic_constraint"};
constexpr std::string_view kRangeInputs[] = {"goal", "symbolic_constraint"};

constexpr std::string_view kNoAliases[] = {""};
constexpr std::string_view kSpatialAliases[] = {"spatial_relations_graph", "spatial_graph",
                                                "spatial_relations"};
constexpr std::string_view kDensityAliases[] = {"density_map", "object_density"};
constexpr std::string_view kSelectionAliases[] = {"selected_objects", "manipulated_object"};
constexpr std::string_view kLogicAliases[] = {"action_order", "plan_order"};
constexpr std::string_view kRangeAliases[] = {"range_adjustment", "parameter_ranges"};

const NodeTypeInfo kTypes[] = {
    {NodeType::kAction, "action", "planning", false, "(goal, state) -> subgoal",
     "A subgoal of the plan, in natural language: a manipulation (pick object_4, place it at "
     "...) or a prerequisite (move the block on top of object_4 out of the way). Planning nodes "
     "are listed in execution order; each becomes one block of the generated program.",
     kActionInputs, "subgoal", std::span(kNoAliases, 0)},
    {NodeType::kSpatialRelation, "spatial_relation_reasoning_node", "spatial relation reasoning",
     true, "S -> Rel(Objects, Adjacency)",
     "Pairwise spatial relations between the objects of the state (on, under, adjacent, "
     "inside, clear, with distances), as a spatial relation graph.",
     kStateInputs, "spatial_relation_graph", kSpatialAliases},
    {NodeType::kObjectDensity, "object_density_analysis_node", "object density analysis", true,
     "S -> Rel(Objects, Density)",
     "How crowded the surroundings of each object are, as a map from object to a density in "
     "[0, 1].",
     kStateInputs, "object_density_map", kDensityAliases},
    {NodeType::kObjectSelection, "object_selection_reasoning_node", "object selection reasoning",
     true, "(G, S, Φ) -> Select(Objects)",
     "Which objects must be manipulated to reach the goal under the symbolic constraint, from "
     "the spatial relations and densities.",
     kSelectionInputs, "manipulated_objects", kSelectionAliases},
    {NodeType::kPlanLogic, "plan_logic_reasoning_node", "plan logic reasoning", true,
     "(G, S, Φ) -> Order(Actions)",
     "The execution order of the manipulated objects that satisfies the goal and the symbolic "
     "constraint (for example top-down unstacking).",
     kLogicInputs, "execution_order", kLogicAliases},
    {NodeType::kParameterRange, "parameter_range_adjustment_node", "parameter range adjustment",
     true, "(G, Φ) -> Refine(ParamDomain)",
     "An instruction to widen or narrow the sampling range of a plan parameter so that it meets "
     "the symbolic constraint (for example: narrow offset_x to [0, 0.04]).",
     kRangeInputs, "range_adjustment_instruction", kRangeAliases},
};

// Other ways a model writes a type: stems without "_node", compared after normalisation.
struct Stem {
  NodeType type;
  std::string_view stem;
};
constexpr Stem kStems[] = {
    {NodeType::kAction, "action"},
    {NodeType::kAction, "planning"},
    {NodeType::kAction, "plan"},
    {NodeType::kAction, "action_planning"},
    {NodeType::kSpatialRelation, "spatial_relation_reasoning"},
    {NodeType::kSpatialRelation, "spatial_relations_reasoning"},
    {NodeType::kSpatialRelation, "spatial_relation"},
    {NodeType::kSpatialRelation, "spatial_reasoning"},
    {NodeType::kSpatialRelation, "spatial_perception"},
    {NodeType::kObjectDensity, "object_density_analysis"},
    {NodeType::kObjectDensity, "object_density_reasoning"},
    {NodeType::kObjectDensity, "object_density"},
    {NodeType::kObjectDensity, "density_analysis"},
    {NodeType::kObjectSelection, "object_selection_reasoning"},
    {NodeType::kObjectSelection, "object_selection"},
    {NodeType::kPlanLogic, "plan_logic_reasoning"},
    {NodeType::kPlanLogic, "plan_logic"},
    {NodeType::kPlanLogic, "logic_reasoning"},
    {NodeType::kParameterRange, "parameter_range_adjustment"},
    {NodeType::kParameterRange, "parameter_range_reasoning"},
    {NodeType::kParameterRange, "parameter_range"},
    {NodeType::kParameterRange, "range_adjustment"},
};

std::string Normalise(std::string_view s) {
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == ' ' || c == '-' || c == '_') {
      if (!out.empty() && out.back() != '_') out += '_';
    } else if (std::isalnum(u) != 0) {
      out += static_cast<char>(std::tolower(u));
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::span<const NodeTypeInfo> NodeTypes() { return kTypes; }

const NodeTypeInfo& Info(NodeType type) { return kTypes[static_cast<std::size_t>(type)]; }

std::string_view ToString(NodeType type) { return Info(type).name; }

std::optional<TypeMatch> ResolveNodeType(std::string_view written) {
  for (const NodeTypeInfo& info : kTypes) {
    if (info.name == written) return TypeMatch{info.type, true};
  }
  std::string key = Normalise(written);
  if (key.ends_with("_node")) key.resize(key.size() - 5);
  if (key.empty()) return std::nullopt;
  std::optional<NodeType> best;
  std::size_t best_distance = 3;  // at most two edits, and only on long names
  for (const Stem& stem : kStems) {
    if (key == stem.stem) return TypeMatch{stem.type, false};
    if (stem.stem.size() < 10) continue;
    const std::size_t d = EditDistance(key, stem.stem);
    if (d < best_distance) {
      best_distance = d;
      best = stem.type;
    }
  }
  if (best) return TypeMatch{*best, false};
  return std::nullopt;
}

std::string_view ToString(Source source) {
  switch (source) {
    case Source::kGoal:
      return "goal";
    case Source::kInitialState:
      return "initial_state";
    case Source::kSymbolicConstraint:
      return "symbolic_constraint";
  }
  return "?";
}

std::optional<SourceMatch> ResolveSource(std::string_view written) {
  for (Source s : {Source::kGoal, Source::kInitialState, Source::kSymbolicConstraint}) {
    if (ToString(s) == written) return SourceMatch{s, true};
  }
  const std::string key = Normalise(written);
  if (key == "goal" || key == "task_goal") return SourceMatch{Source::kGoal, false};
  if (key == "initial_state" || key == "state" || key == "current_state" || key == "scene") {
    return SourceMatch{Source::kInitialState, false};
  }
  if (key == "symbolic_constraint" || key == "symbolic_constraints" || key == "constraint" ||
      key == "constraints" || key == "symbolic_predicate" || key == "symbolic_predicates" ||
      key == "phi") {
    return SourceMatch{Source::kSymbolicConstraint, false};
  }
  return std::nullopt;
}

std::string RenderNodeTypesForPrompt(bool reasoning) {
  std::string out;
  for (const NodeTypeInfo& info : kTypes) {
    if (info.reasoning && !reasoning) continue;
    std::string inputs;
    for (std::string_view in : info.inputs) {
      if (!inputs.empty()) inputs += ", ";
      inputs += fmt::format("\"{}\"", in);
    }
    out += fmt::format("Node type \"{}\" ({} node, {}):\n{}\n", info.name, info.title,
                       info.signature, info.description);
    out += fmt::format(
        "{{\"id\": \"n<k>\", \"type\": \"{}\", \"inputs\": [{}], \"output\": <{}>}}\n\n", info.name,
        inputs,
        info.reasoning ? std::string(info.output) : std::string("the subgoal in natural language"));
  }
  out +=
      "Ids are unique (n1, n2, ...). An input is \"goal\", \"initial_state\", "
      "\"symbolic_constraint\", the id of an earlier node, or the output name of an earlier node "
      "(for example \"spatial_relation_graph\"). Planning nodes appear in execution order.\n";
  return out;
}

}  // namespace ifl::graph
