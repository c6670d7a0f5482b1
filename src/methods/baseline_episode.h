// What the baselines' and ablations' loops share (PRoC3S, LLM³, CaP, InstructFlow without the
// planner or the constraint agent): the task inputs and agent context of one episode, its
// record (EpisodeRecorder), per-round timings, the CCSP check options, the feedback the model
// is shown (perturbed by MethodServices), and the two ways an episode ends (a check that
// succeeds or spends the budget; an agent that fails).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "agents/code_generator.h"
#include "agents/constraint_generator.h"
#include "agents/model_exchange.h"
#include "agents/planner.h"
#include "core/error.h"
#include "core/json.h"
#include "methods/baseline_options.h"
#include "methods/episode_recorder.h"
#include "methods/method.h"
#include "methods/plan_check.h"

namespace ifl::methods {

class BaselineEpisode {
 public:
  // record["options"] holds max_feedback_rounds, ccsp_budget (the task's paper budget unless
  // options.budget is set), ccsp_threads and temperature, plus the method's own
  // `options_json` (which may override them). Errors: the domain has no skill prompt.
  static Result<std::unique_ptr<BaselineEpisode>> Start(const EpisodeSpec& spec,
                                                        MethodServices& services,
                                                        std::string_view method,
                                                        const BaselineOptions& options,
                                                        Json options_json = Json::object());

  const EpisodeSpec& spec() const { return spec_; }
  const domains::TaskInstance& instance() const { return *spec_.instance; }
  const agents::TaskInputs& inputs() const { return inputs_; }
  agents::AgentContext& context() { return context_; }
  MethodServices& services() { return services_; }
  EpisodeObserver* observer() const { return services_.observer; }
  std::int64_t budget() const { return budget_; }

  // Starts round `round`: the context's round, the observer, the lap clock; returns
  // {"round": round, "timings": {}}.
  Json BeginRound(int round);
  // round["timings"][key] = seconds since the last lap (or BeginRound).
  void Lap(Json& round, std::string_view key);

  PlanCheckOptions CheckOptions(int round) const;
  // CheckProgram with CheckOptions(round); an Error is infrastructure.
  Result<PlanCheck> CheckProgram(std::string_view code, int round);

  // Records the program of a round for the observer (the record's part is ProgramRecord).
  void NoteProgram(int round, const agents::GeneratedProgram& program);
  void NoteCheck(int round, const PlanCheck& check);

  // The check's feedback as the model is shown it (MethodServices::perturb_feedback); the
  // round records it as "feedback_shown" when the perturbation changed it.
  std::string Feedback(Json& round_json, const PlanCheck& check, int round) const;

  // Adds the round and finishes when the check succeeded or `round` was the last allowed
  // (max_feedback_rounds); otherwise returns nothing and leaves the round to the caller.
  std::optional<EpisodeOutcome> FinishIfDone(Json& round_json, int round, const PlanCheck& check,
                                             int max_feedback_rounds);
  // A model reply unusable after a re-ask ("agent_error") or a provider failure
  // ("llm_error"): the round is recorded with what it produced, then the episode ends.
  EpisodeOutcome AgentFailure(Json round_json, int round, const Error& error);
  void AddRound(Json round_json) { recorder_.AddRound(std::move(round_json)); }
  EpisodeOutcome Finish(bool success, std::string status, int feedback_rounds, std::string reason);

 private:
  BaselineEpisode(const EpisodeSpec& spec, MethodServices& services, std::string_view method,
                  const BaselineOptions& options, Json options_json);

  EpisodeSpec spec_;
  MethodServices& services_;
  BaselineOptions options_;
  std::int64_t budget_ = 0;
  agents::TaskInputs inputs_;
  EpisodeRecorder recorder_;
  agents::AgentContext context_;
  std::chrono::steady_clock::time_point lap_;
};

// The constraint generator's answer as the record keeps it (as written, printed, diagnosis,
// categorised atoms), the same fields InstructFlow records.
Json ConstraintRecord(const agents::InducedConstraint& constraint);

// agents::ComputeDiagnostics for a failed check, from what the check found (statistics,
// failing examples, goal reason, final state) and the scene the agents saw.
std::string ComputeRoundDiagnostics(const agents::TaskInputs& inputs, const PlanCheck& check);

// What a constraint generator reads after a failed check: the feedback and the computed
// diagnostics, perturbed together by services.perturb_feedback (Table 4: the same wrong ids in
// both). `round_json` gets "diagnostics" (the true text) and, when perturbed,
// "feedback_shown" / "diagnostics_shown".
struct ConstraintInputs {
  std::string feedback;
  std::string diagnostics;
};
ConstraintInputs ShownFailureTexts(const agents::TaskInputs& inputs, const PlanCheck& check,
                                   const MethodServices& services, int round, Json& round_json);

// {"code", "warnings"} plus, when the program has a diff against the previous round, "diff"
// and "lines_changed".
Json ProgramRecord(const agents::GeneratedProgram& program);

}  // namespace ifl::methods
