#include "methods/no_constraints_method.h"

#include "agents/code_generator.h"
#include "agents/planner.h"
#include "graph/graph_diff.h"
#include "methods/baseline_episode.h"
#include "methods/episode_observer.h"
#include "methods/episode_record.h"

namespace ifl::methods {

Result<EpisodeOutcome> NoConstraintsMethod::RunEpisode(const EpisodeSpec& spec,
                                                       MethodServices& services) {
  IFL_ASSIGN_OR_RETURN(
      auto episode, BaselineEpisode::Start(spec, services, Name(), options_,
                                           {{"reasoning", agents::ToString(options_.reasoning)}}));
  const agents::TaskInputs& inputs = episode->inputs();
  graph::InstructionGraph graph;
  std::string code;
  std::string feedback;
  for (int round = 0;; ++round) {
    Json round_json = episode->BeginRound(round);
    auto planned = round == 0 ? agents::ConstructGraph(episode->context(), inputs)
                              : agents::ReviseGraphFromFeedback(episode->context(), inputs, graph,
                                                                feedback, options_.reasoning);
    episode->Lap(round_json, "planner_seconds");
    if (!planned) return episode->AgentFailure(std::move(round_json), round, planned.error());
    std::optional<graph::GraphDiff> diff;
    if (round > 0) diff = graph::Diff(graph, planned->graph);
    graph = std::move(planned->graph);
    round_json["graph"] = GraphRecord(graph, diff ? &*diff : nullptr);
    Json warnings = Json::array();
    for (const auto& w : planned->warnings) warnings.push_back(w.ToString());
    round_json["graph"]["warnings"] = warnings;
    round_json["graph"]["computed_nodes"] = planned->computed_nodes;
    if (episode->observer() != nullptr) {
      episode->observer()->OnGraph(round, graph, diff ? &*diff : nullptr);
    }

    auto program =
        round == 0 ? agents::GenerateProgram(episode->context(), inputs, graph)
                   : agents::RepairProgram(episode->context(), inputs, graph, code,
                                           diff ? diff->rewritten_subgoals : std::vector<int>{});
    episode->Lap(round_json, "codegen_seconds");
    if (!program) return episode->AgentFailure(std::move(round_json), round, program.error());
    code = program->code;
    round_json["program"] = ProgramRecord(*program);
    if (program->diff) {
      round_json["program"]["requested_blocks"] = program->requested_blocks;
      round_json["program"]["unrequested_changes"] = program->unrequested_changes;
    }
    episode->NoteProgram(round, *program);

    IFL_ASSIGN_OR_RETURN(PlanCheck check, episode->CheckProgram(code, round));
    episode->Lap(round_json, "check_seconds");
    round_json["check"] = ToJson(check);
    episode->NoteCheck(round, check);
    if (auto done = episode->FinishIfDone(round_json, round, check, options_.max_feedback_rounds)) {
      return std::move(*done);
    }
    // No constraint generator: the planner reads what the check reported.
    feedback = episode->Feedback(round_json, check, round);
    episode->AddRound(std::move(round_json));
  }
}

}  // namespace ifl::methods
