#include "methods/proc3s_method.h"

#include "agents/program_writer.h"
#include "methods/baseline_episode.h"

namespace ifl::methods {

Result<EpisodeOutcome> Proc3sMethod::RunEpisode(const EpisodeSpec& spec, MethodServices& services) {
  IFL_ASSIGN_OR_RETURN(auto episode, BaselineEpisode::Start(spec, services, Name(), options_));
  agents::ProgramWriter writer(episode->inputs());
  std::string feedback;
  for (int round = 0;; ++round) {
    Json round_json = episode->BeginRound(round);
    auto program =
        round == 0 ? writer.Write(episode->context()) : writer.Revise(episode->context(), feedback);
    episode->Lap(round_json, "model_seconds");
    if (!program) return episode->AgentFailure(std::move(round_json), round, program.error());
    round_json["program"] = ProgramRecord(*program);
    episode->NoteProgram(round, *program);

    IFL_ASSIGN_OR_RETURN(PlanCheck check, episode->CheckProgram(program->code, round));
    episode->Lap(round_json, "check_seconds");
    round_json["check"] = ToJson(check);
    episode->NoteCheck(round, check);
    if (auto done = episode->FinishIfDone(round_json, round, check, options_.max_feedback_rounds)) {
      return std::move(*done);
    }
    // Everything the check observed goes back into the one chat: the top-2 modes, the
    // traceback, or the executed plan with the goal check's verdict.
    feedback = episode->Feedback(round_json, check, round);
    episode->AddRound(std::move(round_json));
  }
}

}  // namespace ifl::methods
