#include "domains/drawing/drawing_instance.h"

#include <algorithm>

#include "core/check.h"
#include "domains/drawing/drawing_twin.h"
#include "domains/drawing/program_api.h"

namespace ifl::drawing {

namespace {

class DrawingInstance final : public domains::TaskInstance {
 public:
  DrawingInstance(DrawingTaskSpec spec, TurtleState truth, std::uint64_t seed, bool embodied)
      : TaskInstance(spec.info, seed),
        check_(std::move(spec.check)),
        embodied_options_(spec.embodied_options),
        truth_(std::move(truth)),
        observed_(truth_),
        embodied_(embodied) {}

  std::string StateText() const override { return observed_.ToString(); }
  domains::ProgramApi MakeProgramApi() const override { return drawing::MakeProgramApi(observed_); }
  OrderedJson SceneJson() const override { return OrderedJson(ToJson(truth_)); }
  OrderedJson ObservedSceneJson() const override { return OrderedJson(ToJson(observed_)); }

  std::unique_ptr<sim::PlanSimulator> MakeSimulator() const override {
    std::unique_ptr<sim::PlanSimulator> twin;
    if (embodied_) {
      twin = std::make_unique<EmbodiedDrawingTwin>(truth_, embodied_options_);
    } else {
      twin = std::make_unique<DrawingTwin>(truth_);
    }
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
    const GoalCheck check = check_(canvas.state());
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
  std::function<GoalCheck(const TurtleState&)> check_;
  EmbodiedOptions embodied_options_;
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
  DrawingTaskSpec spec{
      DrawingInfo(goal), [goal](const TurtleState& state) { return CheckGoal(goal, state); }, {}};
  return MakeDrawingInstance(std::move(spec), std::move(scene), seed, options);
}

std::unique_ptr<domains::TaskInstance> MakeDrawingInstance(
    DrawingTaskSpec spec, TurtleState scene, std::uint64_t seed,
    const domains::InstanceOptions& options) {
  return std::make_unique<DrawingInstance>(std::move(spec), std::move(scene), seed,
                                           options.embodied);
}

}  // namespace ifl::drawing
