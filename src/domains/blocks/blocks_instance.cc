#include "domains/blocks/blocks_instance.h"

#include <fmt/format.h>

#include "core/check.h"
#include "domains/blocks/belief_text.h"
#include "domains/scene_json.h"
#include "sim/twin.h"

namespace ifl::blocks {

namespace {

Json WorldStateToJson(const sim::WorldState& state) {
  Json objects = Json::array();
  for (const sim::ObjectState& o : state.objects) {
    const auto rpy = o.pose.Euler();
    objects.push_back({{"name", o.name},
                       {"pose",
                        {o.pose.position.x(), o.pose.position.y(), o.pose.position.z(), rpy[0],
                         rpy[1], rpy[2]}}});
  }
  Json j{{"objects", std::move(objects)}};
  j["held"] = state.held ? Json(*state.held) : Json(nullptr);
  return j;
}

class TabletopInstance final : public domains::TaskInstance {
 public:
  TabletopInstance(const domains::Task& task, sim::Scene truth,
                   std::shared_ptr<const sim::TwinModel> model, std::uint64_t seed)
      : TaskInstance(TabletopInfo(task), seed),
        task_(&task),
        truth_(std::move(truth)),
        observed_(truth_),
        model_(std::move(model)) {}

  std::string StateText() const override { return BeliefText(observed_); }
  domains::ProgramApi MakeProgramApi() const override { return task_->program_api(observed_); }
  const sim::Scene* ObservedTabletopScene() const override { return &observed_; }
  OrderedJson SceneJson() const override { return domains::SceneToJson(truth_); }
  OrderedJson ObservedSceneJson() const override { return domains::SceneToJson(observed_); }

  std::unique_ptr<sim::PlanSimulator> MakeSimulator() const override {
    if (task_->make_simulator) {
      std::unique_ptr<sim::PlanSimulator> simulator = task_->make_simulator(model_);
      simulator->Reset();
      return simulator;
    }
    auto twin = std::make_unique<sim::Twin>(model_);
    twin->Reset();
    return twin;
  }

  Status ValidatePlan(const Plan& plan, std::string_view where) const override {
    if (task_->validate_plan) return task_->validate_plan(plan, where);
    return {};
  }

  Result<domains::Outcome> Execute(const Plan& plan,
                                   const domains::ExecutionRequest& request) const override {
    const int cap = info().budget.max_env_steps;
    const Plan run_plan(plan.begin(), plan.begin() + std::min<std::ptrdiff_t>(plan.size(), cap));
    Rng rng = Rng::Derive({request.seed, 0x65786563 /* "exec" */});
    const sim::ExecutionResult run =
        sim::Execute(*model_, run_plan,
                     sim::ExecutionOptions{.place_noise_stddev = request.place_noise_stddev}, rng);
    domains::Outcome out;
    out.step_violations = run.step_violations;
    out.executed_actions = int(run_plan.size());
    out.final_state = WorldStateToJson(run.final_state);
    out.goal = task_->check(truth_, run.final_state);
    out.world_state = run.final_state;
    return out;
  }

  std::unique_ptr<domains::TaskInstance> WithObservationNoise(double stddev,
                                                              Rng& rng) const override {
    IFL_CHECK(stddev >= 0.0, "observation noise must be non-negative, got {}", stddev);
    auto copy = std::make_unique<TabletopInstance>(*this);
    for (sim::SceneObject& o : copy->observed_.objects) {
      o.pose.position.x() += rng.Normal(0.0, stddev);
      o.pose.position.y() += rng.Normal(0.0, stddev);
    }
    return copy;
  }

 private:
  const domains::Task* task_;
  sim::Scene truth_;
  sim::Scene observed_;
  std::shared_ptr<const sim::TwinModel> model_;
};

}  // namespace

domains::TaskInfo TabletopInfo(const domains::Task& task) {
  std::vector<std::string> suites{task.suite};
  if (task.domain != task.suite) suites.push_back(task.domain);
  return domains::TaskInfo{task.name, task.domain, std::move(suites), task.goal, task.budget};
}

Result<std::unique_ptr<domains::TaskInstance>> MakeTabletopInstance(
    const domains::Task& task, sim::Scene scene, std::uint64_t seed,
    const domains::InstanceOptions& options) {
  IFL_CHECK(static_cast<bool>(task.program_api), "task {} has no program API", task.name);
  sim::TwinOptions twin_options = task.twin_options;
  // --ycb-dir: the YCB objects' geometry comes from the meshes (the scene keeps the source).
  if (!options.ycb_mesh_dir.empty()) {
    for (const sim::SceneObject& o : scene.objects) {
      if (sim::IsYcb(o.kind)) scene.ycb_mesh_dir = options.ycb_mesh_dir;
    }
  }
  auto model = sim::TwinModel::Build(scene, twin_options);
  if (!model) return std::unexpected(model.error().WithContext(fmt::format("task {}", task.name)));
  return std::make_unique<TabletopInstance>(task, std::move(scene), std::move(*model), seed);
}

}  // namespace ifl::blocks
