// CCSP throughput: samples per second at 1 and 2 worker threads for each registered plan
// family. Today the only family is the fake pick-place pair of tests/ccsp (a C++ program and a
// geometric table); the pyramid and unstack families plug into Families() once the MuJoCo twin
// (sim) and the program runtime are merged. Every run is a failing CSP so the whole budget is
// sampled. Compare items_per_second between the threads:1 and threads:2 rows for the ratio.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <functional>
#include <string>
#include <vector>

#include "ccsp/ccsp_solver.h"
#include "fake_world.h"

namespace ifl::ccsp {
namespace {

namespace fake = ::ifl::ccsp::testing;

struct BenchFamily {
  std::string name;
  std::function<CcspProblem()> make;  // factories for one problem of the family
  std::int64_t budget = 0;
};

// The fake pair: domain (x, y) over the table, pick at a block then place at (x, y); no
// stable region, so every sample fails at step 1. `busy_work` adds per-step arithmetic so a
// sample costs a few microseconds, as a stand-in for a real twin step.
BenchFamily FakePickPlace(int busy_work) {
  BenchFamily f;
  f.name = fmt::format("fake_pick_place/work:{}", busy_work);
  f.budget = 4000;
  f.make = [busy_work] {
    fake::FakeTable t;
    t.blocks = {{"object_2", 0.0, -0.5, 0.02}};
    t.obstacles = {{"object_5", 0.15, -0.4, 0.08}};
    t.stable_regions = std::vector<fake::Rect>{};
    t.busy_work = busy_work;
    const program::ParameterDomain domain{{"x", program::ContinuousSampler{-0.3, 0.3}},
                                          {"y", program::ContinuousSampler{-0.8, -0.2}}};
    CcspProblem p;
    p.make_simulator = [t] { return std::make_unique<fake::FakeTableSimulator>(t); };
    p.make_grounder = [domain] {
      return std::make_unique<fake::FakeProgramGrounder>(
          domain, [](const program::ParameterVector& v, std::uint64_t) {
            return Result<Plan>(
                fake::PickPlace(0.0, -0.5, std::get<double>(v[0]), std::get<double>(v[1])));
          });
    };
    return p;
  };
  return f;
}

// Real families (pyramid, unstack, drawing) are added here when their twin and runtime exist.
std::vector<BenchFamily> Families() { return {FakePickPlace(0), FakePickPlace(400)}; }

void RunFamily(benchmark::State& state, const BenchFamily& family) {
  CcspOptions o;
  o.budget = family.budget;
  o.threads = static_cast<int>(state.range(0));
  const CcspProblem problem = family.make();
  std::int64_t samples = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    o.episode_seed = seed++;
    Result<CcspResult> r = SolveCcsp(problem, o);
    if (!r) {
      state.SkipWithError(r.error().ToString().c_str());
      return;
    }
    samples += r->samples_used;
    benchmark::DoNotOptimize(r->modes.data());
  }
  state.SetItemsProcessed(samples);
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}

const bool kRegistered = [] {
  for (const BenchFamily& f : Families()) {
    benchmark::RegisterBenchmark(("BM_Ccsp/" + f.name).c_str(),
                                 [f](benchmark::State& s) { RunFamily(s, f); })
        ->ArgName("threads")
        ->Arg(1)
        ->Arg(2)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace ifl::ccsp

BENCHMARK_MAIN();
