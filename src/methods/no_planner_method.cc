#include "methods/no_planner_method.h"

#include "agents/constraint_generator.h"
#include "agents/direct_code_generator.h"
#include "agents/failure_diagnostics.h"
#include "methods/baseline_episode.h"
#include "methods/episode_observer.h"

namespace ifl::methods {

Result<EpisodeOutcome> NoPlannerMethod::RunEpisode(const EpisodeSpec& spec,
                                                   MethodServices& services) {
  IFL_ASSIGN_OR_RETURN(auto episode, BaselineEpisode::Start(spec, services, Name(), options_));
  const agents::TaskInputs& inputs = episode->inputs();
  std::string code;
  std::string constraint_text;
  for (int round = 0;; ++round) {
    Json round_json = episode->BeginRound(round);
    auto program = round == 0 ? agents::GenerateProgramDirect(episode->context(), inputs)
                              : agents::RepairProgramFromConstraint(episode->context(), inputs,
                                                                    code, constraint_text);
    episode->Lap(round_json, "codegen_seconds");
    if (!program) return episode->AgentFailure(std::move(round_json), round, program.error());
    code = program->code;
    round_json["program"] = ProgramRecord(*program);
    episode->NoteProgram(round, *program);

    IFL_ASSIGN_OR_RETURN(PlanCheck check, episode->CheckProgram(code, round));
    episode->Lap(round_json, "check_seconds");
    round_json["check"] = ToJson(check);
    episode->NoteCheck(round, check);
    if (auto done = episode->FinishIfDone(round_json, round, check, options_.max_feedback_rounds)) {
      return std::move(*done);
    }

    // The constraint generator as in InstructFlow; its answer goes to the code generator.
    const ConstraintInputs shown =
        ShownFailureTexts(inputs, check, episode->services(), round, round_json);
    auto constraint = agents::InduceConstraint(episode->context(), inputs,
                                               {code, shown.feedback, shown.diagnostics});
    episode->Lap(round_json, "constraints_seconds");
    if (!constraint) return episode->AgentFailure(std::move(round_json), round, constraint.error());
    round_json["constraint"] = ConstraintRecord(*constraint);
    constraint_text = constraint->ForPlanner();
    if (episode->observer() != nullptr) episode->observer()->OnConstraint(round, *constraint);
    episode->AddRound(std::move(round_json));
  }
}

}  // namespace ifl::methods
