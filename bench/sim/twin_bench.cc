// Per-sample cost of the twin on one core (issue 2 targets): (a) a rejected buried-block pick,
// (b) a feasible top-block pick + place on the table with settling, (c) a 6-action pyramid plan.
// Every sample starts with Reset(), as in CCSP.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "sim/twin.h"

namespace ifl::sim {
namespace {

SceneObject Block(const char* name, double x, double y, double z) {
  SceneObject o;
  o.name = name;
  o.pose = Pose::Translation(Vec3(x, y, z));
  return o;
}

SceneObject Bowl(const char* name, double x, double y) {
  SceneObject o;
  o.name = name;
  o.kind = ObjectKind::kBowl;
  o.pose = Pose::Translation(Vec3(x, y, 0.03));
  return o;
}

// The Unstack-like scene: a 3-stack, a 2-stack, a single block and a bowl.
Scene StackScene() {
  Scene s;
  s.objects = {Block("object_0", 0.0, -0.5, 0.02),   Block("object_1", 0.0, -0.5, 0.06),
               Block("object_2", 0.0, -0.5, 0.10),   Block("object_3", 0.15, -0.35, 0.02),
               Block("object_4", 0.15, -0.35, 0.06), Block("object_5", -0.15, -0.65, 0.02),
               Bowl("object_6", -0.15, -0.35)};
  return s;
}

// The Line/Pyramid scene: 3 bowls and 6 blocks spread over the table.
Scene PyramidScene() {
  Scene s;
  s.objects = {Bowl("object_0", -0.15, -0.3),         Bowl("object_1", 0.0, -0.3),
               Bowl("object_2", 0.15, -0.3),          Block("object_3", -0.15, -0.45, 0.02),
               Block("object_4", 0.0, -0.45, 0.02),   Block("object_5", 0.15, -0.45, 0.02),
               Block("object_6", -0.15, -0.65, 0.02), Block("object_7", 0.15, -0.65, 0.02),
               Block("object_8", 0.0, -0.75, 0.02)};
  return s;
}

Action Act(const char* name, double x, double y, double z) { return Action{name, {x, y, z}}; }

void Run(benchmark::State& state, const Scene& scene, const Plan& plan, bool expect_feasible,
         bool stability) {
  TwinOptions opt;
  opt.stability_check = stability;
  auto model = TwinModel::Build(scene, opt);
  if (!model) {
    state.SkipWithError(model.error().message.c_str());
    return;
  }
  Twin twin(*model);
  std::size_t feasible = 0;
  for (auto _ : state) {
    twin.Reset();
    bool ok = true;
    for (std::size_t i = 0; i < plan.size() && ok; ++i) {
      ok = twin.Step(plan[i], static_cast<int>(i)).empty();
    }
    feasible += ok;
    benchmark::DoNotOptimize(ok);
  }
  if ((feasible == static_cast<std::size_t>(state.iterations())) != expect_feasible) {
    state.SkipWithError("unexpected feasibility");
  }
}

void BM_BuriedPickRejected(benchmark::State& state) {
  Run(state, StackScene(), {Act("pick", 0.0, -0.5, 0.02)}, false, false);
}
void BM_TopPickPlaceOnTable(benchmark::State& state) {
  Run(state, StackScene(), {Act("pick", 0.15, -0.35, 0.06), Act("place", 0.1, -0.7, 0.02)}, true,
      false);
}
void BM_PyramidPlan6(benchmark::State& state) {
  Run(state, PyramidScene(),
      {Act("pick", -0.15, -0.45, 0.02), Act("place", -0.02, -0.55, 0.02),
       Act("pick", 0.15, -0.45, 0.02), Act("place", 0.02, -0.55, 0.02),
       Act("pick", 0.0, -0.45, 0.02), Act("place", 0.0, -0.55, 0.06)},
      true, true);
}
void BM_Reset(benchmark::State& state) { Run(state, PyramidScene(), {}, true, false); }

BENCHMARK(BM_BuriedPickRejected)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TopPickPlaceOnTable)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PyramidPlan6)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Reset)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ifl::sim

BENCHMARK_MAIN();
