// Samples per second of the planar drawing twin on a 5-line star plan (Reset + 5 Steps per
// sample), the CCSP inner loop of the Star task. PRoC3S's shapely twin does about 3.5k/s.
// Also the star goal check and the embodied twin (with IK) for comparison.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "core/rng.h"
#include "domains/drawing/embodied_drawing_twin.h"
#include "domains/drawing/scene_generator.h"
#include "domains/drawing/star_check.h"

namespace ifl::drawing {
namespace {

Plan StarPlan(double cx, double cy, double r) {
  std::vector<Point> p;
  for (int k = 0; k < 5; ++k) {
    const double a = (90.0 + 72.0 * k) * std::numbers::pi / 180.0;
    p.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  const int order[6] = {0, 2, 4, 1, 3, 0};
  Plan plan;
  for (int i = 0; i < 5; ++i) {
    const Point a = p[static_cast<std::size_t>(order[i])];
    const Point b = p[static_cast<std::size_t>(order[i + 1])];
    plan.push_back(Action{"draw_line", {a.x, a.y, b.x, b.y}});
  }
  return plan;
}

// a different star per sample, as a sampler would produce
std::vector<Plan> Plans(int n) {
  Rng rng(7);
  std::vector<Plan> plans;
  for (int i = 0; i < n; ++i) {
    plans.push_back(StarPlan(rng.Uniform(20, 80), rng.Uniform(20, 80), rng.Uniform(5, 30)));
  }
  return plans;
}

TurtleState Scene() {
  Rng rng = Rng::Derive({0});
  return *GenerateScene(rng);
}

template <typename Twin>
void RunSamples(benchmark::State& state, Twin& twin) {
  const std::vector<Plan> plans = Plans(1024);
  std::size_t i = 0;
  std::size_t violations = 0;
  for (auto _ : state) {
    const Plan& plan = plans[i++ & 1023];
    twin.Reset();
    for (int k = 0; k < 5; ++k)
      violations += twin.Step(plan[static_cast<std::size_t>(k)], k).size();
    benchmark::DoNotOptimize(violations);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));  // samples
}

void BM_PlanarStarSample(benchmark::State& state) {
  DrawingTwin twin(Scene());
  RunSamples(state, twin);
}
BENCHMARK(BM_PlanarStarSample);

void BM_EmbodiedStarSample(benchmark::State& state) {
  EmbodiedDrawingTwin twin(Scene());
  RunSamples(state, twin);
}
BENCHMARK(BM_EmbodiedStarSample);

void BM_StarGoalCheck(benchmark::State& state) {
  const Plan plan = StarPlan(50, 50, 30);
  std::vector<Segment> lines;
  for (const Action& a : plan) {
    lines.push_back({{std::get<double>(a.params[0]), std::get<double>(a.params[1])},
                     {std::get<double>(a.params[2]), std::get<double>(a.params[3])}});
  }
  for (auto _ : state) {
    GoalCheck r = CheckStar(lines);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_StarGoalCheck);

}  // namespace
}  // namespace ifl::drawing

BENCHMARK_MAIN();
