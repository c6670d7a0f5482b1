#include "methods/baseline_episode.h"

#include <fmt/core.h>

#include "agents/failure_diagnostics.h"
#include "agents/program_diff.h"
#include "constraints/printer.h"
#include "constraints/vocabulary.h"
#include "core/check.h"
#include "methods/episode_observer.h"
#include "methods/task_inputs.h"

namespace ifl::methods {

BaselineEpisode::BaselineEpisode(const EpisodeSpec& spec, MethodServices& services,
                                 std::string_view method, const BaselineOptions& options,
                                 Json options_json)
    : spec_(spec),
      services_(services),
      options_(options),
      budget_(options.budget > 0 ? options.budget : spec.instance->info().budget.paper_samples),
      recorder_(spec, method, *services.provider, std::move(options_json)),
      context_(recorder_.MakeContext(services.provider, options.temperature)),
      lap_(std::chrono::steady_clock::now()) {}

Result<std::unique_ptr<BaselineEpisode>> BaselineEpisode::Start(const EpisodeSpec& spec,
                                                                MethodServices& services,
                                                                std::string_view method,
                                                                const BaselineOptions& options,
                                                                Json options_json) {
  IFL_CHECK(spec.instance != nullptr && services.provider != nullptr && services.runtime != nullptr,
            "RunEpisode needs a task instance, a provider and a runtime");
  if (services.observer != nullptr) services.observer->OnEpisodeStart(spec, method);
  const domains::ProgramApi api = spec.instance->MakeProgramApi();
  IFL_ASSIGN_OR_RETURN(agents::TaskInputs inputs,
                       MakeTaskInputs(*spec.instance, api, options.vision));
  const std::int64_t budget =
      options.budget > 0 ? options.budget : spec.instance->info().budget.paper_samples;
  Json recorded = {{"max_feedback_rounds", options.max_feedback_rounds},
                   {"ccsp_budget", budget},
                   {"ccsp_threads", options.threads},
                   {"temperature", options.temperature}};
  if (options.vision) recorded["vision"] = true;
  for (auto it = options_json.begin(); it != options_json.end(); ++it) recorded[it.key()] = *it;
  std::unique_ptr<BaselineEpisode> episode(
      new BaselineEpisode(spec, services, method, options, std::move(recorded)));
  episode->inputs_ = std::move(inputs);
  return episode;
}

Json BaselineEpisode::BeginRound(int round) {
  context_.round = round;
  if (observer() != nullptr) observer()->OnRoundStart(round);
  lap_ = std::chrono::steady_clock::now();
  return {{"round", round}, {"timings", Json::object()}};
}

void BaselineEpisode::Lap(Json& round, std::string_view key) {
  const auto now = std::chrono::steady_clock::now();
  round["timings"][std::string(key)] = std::chrono::duration<double>(now - lap_).count();
  lap_ = now;
}

PlanCheckOptions BaselineEpisode::CheckOptions(int round) const {
  PlanCheckOptions o;
  o.budget = budget_;
  o.threads = options_.threads;
  o.ground_batch = options_.ground_batch;
  o.episode_seed = spec_.seed;
  o.round = std::uint64_t(round);
  if (EpisodeObserver* obs = observer(); obs != nullptr) {
    o.on_progress = [obs](const ccsp::CcspProgress& p) { obs->OnCcspProgress(p); };
  }
  return o;
}

Result<PlanCheck> BaselineEpisode::CheckProgram(std::string_view code, int round) {
  return methods::CheckProgram(code, instance(), *services_.runtime, CheckOptions(round));
}

void BaselineEpisode::NoteProgram(int round, const agents::GeneratedProgram& program) {
  if (observer() != nullptr) observer()->OnProgram(round, program);
}

void BaselineEpisode::NoteCheck(int round, const PlanCheck& check) {
  if (observer() != nullptr) observer()->OnCheck(round, check);
}

std::string BaselineEpisode::Feedback(Json& round_json, const PlanCheck& check, int round) const {
  std::string shown = services_.PerturbFeedback(check.feedback, round);
  if (shown != check.feedback) round_json["feedback_shown"] = shown;
  return shown;
}

std::optional<EpisodeOutcome> BaselineEpisode::FinishIfDone(Json& round_json, int round,
                                                            const PlanCheck& check,
                                                            int max_feedback_rounds) {
  if (check.outcome == CheckOutcome::kSuccess) {
    AddRound(std::move(round_json));
    return Finish(true, "success", round,
                  fmt::format("goal met in round {}: {}", round,
                              check.goal ? check.goal->reason : std::string("(no goal check)")));
  }
  if (round >= max_feedback_rounds) {
    AddRound(std::move(round_json));
    const std::string reason =
        max_feedback_rounds == 0
            ? fmt::format("the plan failed and the method has no feedback; check: {}",
                          ToString(check.outcome))
            : fmt::format("no success within {} feedback round{}; last check: {}",
                          max_feedback_rounds, max_feedback_rounds == 1 ? "" : "s",
                          ToString(check.outcome));
    return Finish(false, "failure", round, reason);
  }
  return std::nullopt;
}

EpisodeOutcome BaselineEpisode::AgentFailure(Json round_json, int round, const Error& error) {
  round_json["error"] = error.ToString();
  AddRound(std::move(round_json));
  const bool parse = error.code == ErrorCode::kParse;
  return Finish(false, parse ? "agent_error" : "llm_error", round, error.ToString());
}

EpisodeOutcome BaselineEpisode::Finish(bool success, std::string status, int feedback_rounds,
                                       std::string reason) {
  return recorder_.Finish(success, std::move(status), feedback_rounds, std::move(reason),
                          observer());
}

Json ConstraintRecord(const agents::InducedConstraint& c) {
  Json categories = Json::array();
  for (const auto& a : constraints::Classify(c.reply.constraint)) {
    categories.push_back({{"atom", constraints::Print(c.reply.constraint.atoms[a.atom_index])},
                          {"category", constraints::ToString(a.category)},
                          {"relational", a.relational}});
  }
  return {{"as_written", c.reply.text},
          {"printed", c.printed},
          {"diagnosis", c.reply.explanation},
          {"atoms", categories}};
}

std::string ComputeRoundDiagnostics(const agents::TaskInputs& inputs, const PlanCheck& check) {
  agents::FailureContext failure;
  failure.kind = check.failure_kind();
  failure.statistics = check.ccsp ? &check.ccsp->statistics : nullptr;
  failure.examples = check.examples;
  if (check.goal) failure.goal_reason = check.goal->reason;
  if (check.execution && check.execution->world_state) {
    failure.final_state = &*check.execution->world_state;
  }
  return agents::ComputeDiagnostics(inputs.scene, failure);
}

ConstraintInputs ShownFailureTexts(const agents::TaskInputs& inputs, const PlanCheck& check,
                                   const MethodServices& services, int round, Json& round_json) {
  ConstraintInputs shown{check.feedback, ComputeRoundDiagnostics(inputs, check)};
  round_json["diagnostics"] = shown.diagnostics;
  services.PerturbFeedbackAndDiagnostics(shown.feedback, shown.diagnostics, round);
  if (shown.feedback != check.feedback) round_json["feedback_shown"] = shown.feedback;
  if (shown.diagnostics != round_json["diagnostics"].get<std::string>()) {
    round_json["diagnostics_shown"] = shown.diagnostics;
  }
  return shown;
}

Json ProgramRecord(const agents::GeneratedProgram& program) {
  Json j = {{"code", program.code}, {"warnings", program.warnings}};
  if (program.diff) {
    j["diff"] = agents::ToJson(*program.diff);
    j["lines_changed"] = program.diff->lines_changed();
  }
  return j;
}

}  // namespace ifl::methods
