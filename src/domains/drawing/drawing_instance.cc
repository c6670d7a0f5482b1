#include "domains/drawing/drawing_instance.h"

#include <algorithm>

#include "core/check.h"
#include "domains/drawing/drawing_twin.h"
#include "domains/drawing/program_api.h"

namespace ifl::drawing {

namespace {

class DrawingInstance final : public domains::TaskInstance {
 public:
  DrawingInstance(DrawingGoal goal, TurtleState truth, std::uint64_t seed, bool embodied)
      : TaskInstance(DrawingInfo(goal), seed),
        goal_(goal),
        truth_(std::move(truth)),
        observed_(truth_),
        embodied_(embodied) {}

  std::string StateText() const override { return observed_.ToString(); }
  domains::ProgramApi MakeProgramApi() const override { return drawing::MakeProgramApi(observed_); }
  OrderedJson SceneJson() const override { return OrderedJson(ToJson(truth_)); }
  OrderedJson ObservedSceneJson() const override { return OrderedJson(ToJson(observed_)); }

  std::unique_ptr<sim::PlanSimulator> MakeSimulator() const override {
    auto twin = MakeDrawingTwin(truth_, embodied_);
    twin->Reset();
    return twin;
  }

  Status ValidatePlan(const Plan& plan, std::string_view where) const override {
    return ValidateDrawingPlan(plan, where);
  }

  Result<domains::Outcome> Execute(const Plan& plan,
                                   const domains::ExecutionRequest& /*request*/) const override {
    IFL_TRY(ValidateDrawingPlan(plan, "plan"));
    const int n = std::min<int>(int(plan.size()), info().budget.max_env_steps);
    DrawingTwin canvas(truth_);
    canvas.Reset();
    domains::Outcome out;
    for (int i = 0; i < n; ++i) out.step_violations.push_back(canvas.Step(plan[i], i));
    out.executed_actions = n;
    out.final_state = ToJson(canvas.state());
    const GoalCheck check = CheckGoal(goal_, canvas.state());
    out.goal = domains::GoalResult{check.passed, check.reason};
    return out;
  }

  std::unique_ptr<domains::TaskInstance> WithObservationNoise(double stddev,
                                                              Rng& rng) const override {
    IFL_CHECK(stddev >= 0.0, "observation noise must be non-negative, got {}", stddev);
    auto copy = std::make_unique<DrawingInstance>(*this);
    for (Obstacle& o : copy->observed_.obstacles) {
      o.x_pos += rng.Normal(0.0, stddev);
      o.y_pos += rng.Normal(0.0, stddev);
    }
    return copy;
  }

 private:
  DrawingGoal goal_;
  TurtleState truth_;
  TurtleState observed_;
  bool embodied_ = false;
};

}  // namespace

domains::TaskInfo DrawingInfo(DrawingGoal goal) {
  const DrawingTaskInfo& info = Info(goal);
  domains::Budget budget{.protocol_samples = kDrawingSampleBudget,
                         .paper_samples = kDrawingSampleBudget,
                         .max_env_steps = kDrawingMaxEnvSteps};
  return domains::TaskInfo{
      std::string(info.name), "drawing", {"paper", "drawing"}, std::string(info.goal_text), budget};
}

std::unique_ptr<domains::TaskInstance> MakeDrawingInstance(
    DrawingGoal goal, TurtleState scene, std::uint64_t seed,
    const domains::InstanceOptions& options) {
  return std::make_unique<DrawingInstance>(goal, std::move(scene), seed, options.embodied);
}

}  // namespace ifl::drawing
