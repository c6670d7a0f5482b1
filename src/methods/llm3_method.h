// LLM³ (protocol §1.7): in one chat the model writes a grounded plan, a literal action list
// with no free parameters; the plan is simulated once on the twin (break at the first
// violating step) and, when it passes, executed and goal-checked. The failing step's raw list
// of violations (or the goal check) is the feedback, for at most `max_feedback_rounds` rounds.
// docs/methods.md.
#pragma once

#include "core/action.h"
#include "methods/baseline_options.h"
#include "methods/method.h"
#include "methods/plan_check.h"

namespace ifl::methods {

class Llm3Method final : public Method {
 public:
  explicit Llm3Method(BaselineOptions options = {}) : options_(options) {}
  std::string_view Name() const override { return "llm3"; }
  Result<EpisodeOutcome> RunEpisode(const EpisodeSpec& spec, MethodServices& services) override;

 private:
  BaselineOptions options_;
};

// The check of a grounded plan: ValidatePlan (an invalid plan is a program error of the
// plan), one simulation on a fresh simulator of the true scene with break-on-first-violation
// (a violation: infeasible, feedback "Step i, Action a, Violations: ['...', ...]"; an empty
// plan: infeasible too), then ExecuteAndJudge. `twin` receives the simulation's record
// ({"feasible", "failing_step", "failing_action", "violations"}). An Error is infrastructure.
Result<PlanCheck> CheckGroundedPlan(const Plan& plan, const domains::TaskInstance& instance,
                                    const PlanCheckOptions& options, Json& twin);

}  // namespace ifl::methods
