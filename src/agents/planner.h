// The InstructFlow Planner (paper §3.2): construct builds the first instruction graph
// (planning nodes only) from the goal and state; revise inserts reasoning nodes upstream of
// the subgoals a symbolic constraint affects and rewrites those subgoals. With computed
// reasoning (the default) the spatial-relation and density nodes get exact outputs from the
// state (spatial_reasoning.h); with ReasoningMode::kLlm the model's outputs are kept.
#pragma once

#include <string>
#include <vector>

#include "agents/model_exchange.h"
#include "core/error.h"
#include "graph/graph_builder.h"
#include "graph/instruction_graph.h"
#include "sim/scene.h"

namespace ifl::agents {

enum class ReasoningMode { kComputed, kLlm };
std::string_view ToString(ReasoningMode mode);
Result<ReasoningMode> ParseReasoningMode(std::string_view text);  // "computed" | "llm"

// What every agent of an episode is given about the task.
struct TaskInputs {
  std::string goal;
  std::string state_text;             // the belief text the model reads
  const sim::Scene* scene = nullptr;  // for exact reasoning and diagnostics
  std::string preamble;               // the shared system message (prompt_library.h SharedPreamble)
  // --vision (the paper's Table 5): pictures of the initial scene (front, top) attached to the
  // first prompt of the planner (InstructFlow) or of the program writer (PRoC3S); empty
  // otherwise, and then the prompts are exactly those without vision.
  std::vector<llm::Image> scene_pictures;
};

// The sentence appended to a first prompt that carries the scene pictures.
inline constexpr std::string_view kScenePicturesNote =
    "\n\nAttached are two pictures of the initial scene: from the front (the robot's side of the "
    "table at the back) and from straight above (x to the right, the robot's side at the top).";

// The messages of a one-question exchange: the shared preamble as the system message, then
// `user`.
std::vector<llm::Message> TaskChat(const TaskInputs& inputs, std::string user);

struct PlannerResult {
  graph::InstructionGraph graph;
  std::vector<graph::Diagnostic> warnings;
  std::vector<std::string> computed_nodes;  // ids whose outputs were computed from the state
};

Result<PlannerResult> ConstructGraph(AgentContext& context, const TaskInputs& inputs);
Result<PlannerResult> ReviseGraph(AgentContext& context, const TaskInputs& inputs,
                                  const graph::InstructionGraph& last,
                                  std::string_view symbolic_constraint, ReasoningMode mode);
// The "w/o Constraint agent" ablation's revision: the same task as ReviseGraph, but the
// planner reads the check's raw feedback (prompts/roles/planner_revise_feedback.md) instead
// of a diagnosis and symbolic constraints.
Result<PlannerResult> ReviseGraphFromFeedback(AgentContext& context, const TaskInputs& inputs,
                                              const graph::InstructionGraph& last,
                                              std::string_view feedback, ReasoningMode mode);

// Replaces the outputs of spatial-relation and density nodes by the exact values for `scene`
// (marking them "source": "computed"); the ids replaced are appended to `replaced`.
Result<graph::InstructionGraph> InjectComputedReasoning(const graph::InstructionGraph& graph,
                                                        const sim::Scene& scene,
                                                        std::vector<std::string>* replaced);

// Eq. (3)'s Encode: every planning node's subgoal, numbered in plan order, each followed by
// the outputs of the reasoning nodes it depends on.
std::string EncodeSubgoals(const graph::InstructionGraph& graph);

}  // namespace ifl::agents
