#include "agents/planner.h"

#include <fmt/core.h>

#include "agents/prompt_library.h"
#include "agents/spatial_reasoning.h"
#include "agents/thinking.h"
#include "graph/graph_json.h"
#include "graph/node_type.h"

namespace ifl::agents {

std::string_view ToString(ReasoningMode mode) {
  return mode == ReasoningMode::kComputed ? "computed" : "llm";
}

Result<ReasoningMode> ParseReasoningMode(std::string_view text) {
  if (text == "computed") return ReasoningMode::kComputed;
  if (text == "llm") return ReasoningMode::kLlm;
  return MakeError(ErrorCode::kInvalidArgument,
                   fmt::format("reasoning mode must be \"computed\" or \"llm\", not \"{}\"", text));
}

namespace {

Result<PlannerResult> ParsePlanningReply(std::string_view full_reply, bool planning_only) {
  const WithoutThinking answer = StripThinking(full_reply);
  const std::string_view reply = answer.text;
  IFL_ASSIGN_OR_RETURN(graph::BuiltGraph built, graph::ParseGraphReply(reply));
  if (!answer.note.empty()) {
    built.warnings.push_back({graph::Diagnostic::Severity::kWarning, "reply", "", answer.note});
  }
  if (built.graph.PlanningNodes().empty()) {
    return MakeError(ErrorCode::kParse,
                     "the graph has no planning node (type \"action\"); every subgoal the "
                     "program implements must be a planning node",
                     "reply");
  }
  if (planning_only) {
    std::string found;
    for (const graph::Node* n : built.graph.ReasoningNodes()) {
      found += fmt::format("{}{} ({})", found.empty() ? "" : ", ", n->id, graph::ToString(n->type));
    }
    if (!found.empty()) {
      return MakeError(ErrorCode::kParse,
                       fmt::format("the first graph must contain planning nodes only (type "
                                   "\"action\"); remove the reasoning nodes {}",
                                   found),
                       "reply");
    }
  }
  return PlannerResult{std::move(built.graph), std::move(built.warnings), {}};
}

}  // namespace

std::vector<llm::Message> TaskChat(const TaskInputs& inputs, std::string user) {
  return {llm::Message::System(inputs.preamble), llm::Message::User(std::move(user))};
}

Result<PlannerResult> ConstructGraph(AgentContext& context, const TaskInputs& inputs) {
  IFL_ASSIGN_OR_RETURN(std::string user, RenderPrompt("roles/planner_construct",
                                                      {{"task_goal", inputs.goal},
                                                       {"initial_state", inputs.state_text}}));
  ReplyParser<PlannerResult> parse = [](std::string_view reply) {
    return ParsePlanningReply(reply, /*planning_only=*/true);
  };
  std::vector<llm::Message> messages = TaskChat(inputs, std::move(user));
  if (!inputs.scene_pictures.empty()) {
    messages.back().text += kScenePicturesNote;
    messages.back().images = inputs.scene_pictures;
  }
  return AskParsed(context, "planner", "construct", std::move(messages), parse);
}

namespace {

// ReviseGraph and ReviseGraphFromFeedback: `template_name` with the failure text under
// `failure_key`.
Result<PlannerResult> Revise(AgentContext& context, const TaskInputs& inputs,
                             const graph::InstructionGraph& last, std::string_view template_name,
                             std::string_view failure_key, std::string_view failure,
                             ReasoningMode mode) {
  std::string note;
  if (mode == ReasoningMode::kComputed && inputs.scene != nullptr) {
    note = fmt::format(
        ". Exception: the outputs of spatial_relation_reasoning_node and "
        "object_density_analysis_node are computed exactly by the system from the state and "
        "replace what you write; use these values:\nSpatial relations:\n{}Object density:\n{}",
        ToText(ComputeSpatialRelations(*inputs.scene)),
        ToText(ComputeObjectDensity(*inputs.scene)));
  }
  PromptVars vars = {{"task_goal", inputs.goal},
                     {"initial_state", inputs.state_text},
                     {"last_graph", graph::GraphToJson(last).dump(2)},
                     {"reasoning_note", note},
                     {"node_types", graph::RenderNodeTypesForPrompt(true)}};
  vars[std::string(failure_key)] = std::string(failure);
  IFL_ASSIGN_OR_RETURN(std::string user, RenderPrompt(template_name, vars));
  ReplyParser<PlannerResult> parse = [](std::string_view reply) {
    return ParsePlanningReply(reply, /*planning_only=*/false);
  };
  IFL_ASSIGN_OR_RETURN(PlannerResult result, AskParsed(context, "planner", "revise",
                                                       TaskChat(inputs, std::move(user)), parse));
  if (mode == ReasoningMode::kComputed && inputs.scene != nullptr) {
    IFL_ASSIGN_OR_RETURN(
        result.graph, InjectComputedReasoning(result.graph, *inputs.scene, &result.computed_nodes));
  }
  return result;
}

}  // namespace

Result<PlannerResult> ReviseGraph(AgentContext& context, const TaskInputs& inputs,
                                  const graph::InstructionGraph& last,
                                  std::string_view symbolic_constraint, ReasoningMode mode) {
  return Revise(context, inputs, last, "roles/planner_revise", "symbolic_constraint",
                symbolic_constraint, mode);
}

Result<PlannerResult> ReviseGraphFromFeedback(AgentContext& context, const TaskInputs& inputs,
                                              const graph::InstructionGraph& last,
                                              std::string_view feedback, ReasoningMode mode) {
  return Revise(context, inputs, last, "roles/planner_revise_feedback", "failure_feedback",
                feedback, mode);
}

Result<graph::InstructionGraph> InjectComputedReasoning(const graph::InstructionGraph& g,
                                                        const sim::Scene& scene,
                                                        std::vector<std::string>* replaced) {
  Json j = graph::GraphToJson(g);
  bool any = false;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const graph::Node& n = g.nodes()[i];
    Json value;
    if (n.type == graph::NodeType::kSpatialRelation) {
      value = ToJson(ComputeSpatialRelations(scene));
    } else if (n.type == graph::NodeType::kObjectDensity) {
      value = ToJson(ComputeObjectDensity(scene));
    } else {
      continue;
    }
    Json& node = j["nodes"][i];
    if (n.output != value.dump())
      node["model_output"] = n.payload.is_null() ? Json(n.output) : n.payload;
    node["output"] = std::move(value);
    node["source"] = "computed";
    node.erase("subgoal");
    if (replaced != nullptr) replaced->push_back(n.id);
    any = true;
  }
  if (!any) return g;
  IFL_ASSIGN_OR_RETURN(graph::BuiltGraph built, graph::GraphFromJson(j, "computed-graph"));
  return std::move(built.graph);
}

std::string EncodeSubgoals(const graph::InstructionGraph& g) {
  std::string out;
  for (const graph::Subgoal& s : g.Subgoals()) {
    out += fmt::format("{}. {}\n", s.k, s.text);
    const auto context = g.ReasoningContext(s.node_id);
    if (context.empty()) continue;
    out += "   Refinements from the reasoning nodes it depends on:\n";
    for (const graph::Node* r : context) {
      out += fmt::format("   - {} ({}): {}\n", graph::Info(r->type).title, r->id, r->output);
    }
  }
  return out;
}

}  // namespace ifl::agents
