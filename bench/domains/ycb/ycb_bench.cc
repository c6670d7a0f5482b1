// Arrange-YCB twin cost per CCSP sample: Reset() + a feasible pick [object, grasp] + place
// [object, grasp, pose] (settle and placement check included), a rejected grasp, and the
// grasp sampler. Target: <= 3 ms per feasible pick + place (issue 9).
#include <benchmark/benchmark.h>

#include "core/check.h"
#include "domains/task_registry.h"
#include "domains/ycb/grasp_sampler.h"
#include "domains/ycb/ycb_scenes.h"
#include "sim/twin.h"
#include "sim/ycb_objects.h"

namespace {

using namespace ifl;

struct Fixture {
  sim::Scene scene;
  std::shared_ptr<const sim::TwinModel> model;
};

Fixture Stacking() {
  const auto* task = domains::FindTask("ycb-stacking");
  IFL_CHECK(task != nullptr);
  Fixture f;
  f.scene = *task->SceneForSeed(1);
  f.model = *sim::TwinModel::Build(f.scene, task->twin_options);
  return f;
}

// The apple (object_2) onto the potted meat can (object_1), as in the goal test.
Plan AppleOnCan(const sim::Scene& scene) {
  const auto& can = sim::YcbInfo(sim::ObjectKind::kPottedMeatCan);
  const auto& apple = sim::YcbInfo(sim::ObjectKind::kApple);
  const Vec3 c = scene.Find("object_1")->pose.position;
  const Pose target = Pose::FromXyzRpy(
      c.x(), c.y(), can.com_height + can.bounds_max.z() + apple.com_height, 0, 0, 0);
  const Pose g = ycb::MakeGrasp(0, 0, 0);
  return {Action{"pick", {std::string("object_2"), g}},
          Action{"place", {std::string("object_2"), g, target}}};
}

void BM_FeasiblePickPlace(benchmark::State& state) {
  const Fixture f = Stacking();
  const Plan plan = AppleOnCan(f.scene);
  sim::Twin twin(f.model);
  for (auto _ : state) {
    twin.Reset();
    std::size_t n = 0;
    for (std::size_t i = 0; i < plan.size(); ++i)
      n += twin.Step(plan[i], static_cast<int>(i)).size();
    IFL_CHECK(n == 0, "the benchmark plan must be feasible");
    benchmark::DoNotOptimize(n);
  }
}
BENCHMARK(BM_FeasiblePickPlace)->Unit(benchmark::kMillisecond);

void BM_FeasiblePickPlaceOnTable(benchmark::State& state) {
  const Fixture f = Stacking();
  const Pose g = ycb::MakeGrasp(0, 0, 0);
  const Plan plan = {
      Action{"pick", {std::string("object_0"), g}},
      Action{"place", {std::string("object_0"), g, Pose::FromXyzRpy(0.0, -0.5, 0.0213, 0, 0, 0)}}};
  sim::Twin twin(f.model);
  twin.Reset();
  std::size_t first = 0;
  for (const auto& a : plan) first += twin.Step(a, 0).size();
  if (first != 0) {
    state.SkipWithError("the table target is occupied in this scene");
    return;
  }
  for (auto _ : state) {
    twin.Reset();
    std::size_t n = 0;
    for (std::size_t i = 0; i < plan.size(); ++i)
      n += twin.Step(plan[i], static_cast<int>(i)).size();
    benchmark::DoNotOptimize(n);
  }
}
BENCHMARK(BM_FeasiblePickPlaceOnTable)->Unit(benchmark::kMillisecond);

void BM_RejectedGrasp(benchmark::State& state) {
  const Fixture f = Stacking();
  // 6 cm off the apple's centre: nothing between the pads.
  const Action pick{"pick", {std::string("object_2"), ycb::MakeGrasp(0.06, 0.0, 0.0)}};
  sim::Twin twin(f.model);
  for (auto _ : state) {
    twin.Reset();
    benchmark::DoNotOptimize(twin.Step(pick, 0));
  }
}
BENCHMARK(BM_RejectedGrasp)->Unit(benchmark::kMicrosecond);

void BM_GraspSampler(benchmark::State& state) {
  const Fixture f = Stacking();
  ycb::GraspSampler sampler(f.model);
  Rng rng(7);
  int i = 0;
  for (auto _ : state) {
    const std::string name = f.scene.objects[static_cast<std::size_t>(i++ % 6)].name;
    benchmark::DoNotOptimize(sampler.Sample(name, rng));
  }
}
BENCHMARK(BM_GraspSampler)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
