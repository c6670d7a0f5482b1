// CCSP throughput: samples per second at 1 and 2 worker threads, grounding batch 1, 8 and 0
// (adaptive, the methods' default; ccsp/batch_sizer.h), for each registered plan family: the fake
// pick-place pair of tests/ccsp (a C++ program and a geometric table), and the real families on
// catalog task instances (hand-written fixture programs of tests/data/programs in the sandboxed
// Python runtime): unstack and pyramid in the MuJoCo twin, and a free star in the planar and the
// embodied drawing twin. Every real run samples the whole budget. Compare samples_per_s between the
// threads:1 and threads:2 rows.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ccsp/ccsp_solver.h"
#include "ccsp/task_problem.h"
#include "core/check.h"
#include "core/json.h"
#include "domains/task_instance.h"
#include "fake_world.h"

namespace ifl::ccsp {
namespace {

namespace fake = ::ifl::ccsp::testing;

struct Prepared {
  CcspProblem problem;
  std::shared_ptr<void> owner;  // keeps what the factories refer to alive
};

struct BenchFamily {
  std::string name;
  std::function<Prepared()> make;  // factories for one problem of the family
  std::int64_t budget = 0;
  bool stop_at_first_feasible = true;
};

// A grounder that forwards to a PythonProgram owned elsewhere, so that the benchmark loop
// reuses warm workers instead of starting new ones on every SolveCcsp call.
class BorrowedGrounder final : public program::Grounder {
 public:
  explicit BorrowedGrounder(program::Grounder& g) : g_(g) {}
  const program::ParameterDomain& domain() const override { return g_.domain(); }
  Result<Plan> Ground(const program::ParameterVector& p, std::uint64_t seed) override {
    return g_.Ground(p, seed);
  }
  std::vector<Result<Plan>> GroundBatch(const std::vector<program::ParameterVector>& p,
                                        const std::vector<std::uint64_t>& s) override {
    return g_.GroundBatch(p, s);
  }
  std::optional<program::GroundingCost> cost() const override { return g_.cost(); }

 private:
  program::Grounder& g_;
};

// A real family: `program` (tests/data/programs) on the catalog instance of `task` for seed
// `seed`, with two warm PythonPrograms handed out in turn.
BenchFamily RealFamily(std::string task, std::uint64_t seed, std::string program,
                       std::int64_t budget, domains::InstanceOptions options = {},
                       std::string suffix = "") {
  BenchFamily f;
  f.name = fmt::format("{}/{}{}", task, program.substr(0, program.find('.')), suffix);
  f.budget = budget;
  f.stop_at_first_feasible = false;  // the whole budget, feasible or not
  f.make = [task, seed, program, options] {
    struct Owner {
      std::unique_ptr<TaskProblem> problem;
      std::vector<std::unique_ptr<program::Grounder>> grounders;
      std::size_t next = 0;
    };
    auto owner = std::make_shared<Owner>();
    auto text = ReadFile(std::string(IFL_SOURCE_DIR) + "/tests/data/programs/" + program);
    IFL_CHECK(text.has_value(), "{}", text.error().ToString());
    auto p = TaskProblem::ForTask(task, seed, *text, options);
    IFL_CHECK(p.has_value(), "{}", p.error().ToString());
    owner->problem = std::move(*p);
    CcspProblem base = owner->problem->Problem();
    for (int i = 0; i < 2; ++i) {
      owner->grounders.push_back(base.make_grounder());
      IFL_CHECK(owner->grounders.back() != nullptr, "{}", owner->problem->load_error());
    }
    Prepared out;
    out.problem.make_simulator = base.make_simulator;
    Owner* o = owner.get();
    out.problem.make_grounder = [o]() -> std::unique_ptr<program::Grounder> {
      return std::make_unique<BorrowedGrounder>(*o->grounders[o->next++ % o->grounders.size()]);
    };
    out.owner = owner;
    return out;
  };
  return f;
}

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
    Prepared prepared;
    CcspProblem& p = prepared.problem;
    p.make_simulator = [t] { return std::make_unique<fake::FakeTableSimulator>(t); };
    p.make_grounder = [domain] {
      return std::make_unique<fake::FakeProgramGrounder>(
          domain, [](const program::ParameterVector& v, std::uint64_t) {
            return Result<Plan>(
                fake::PickPlace(0.0, -0.5, std::get<double>(v[0]), std::get<double>(v[1])));
          });
    };
    return prepared;
  };
  return f;
}

// star_free.py draws a pentagram with free centre, radius and rotation. On star seed 1 about
// 9 % of the samples are feasible stars; about 52 % cut an obstacle and 39 % leave the canvas
// (most at their first line). Grounding through the Python worker dominates: the planar twin
// costs about a microsecond per sample, the embodied one adds the UR5e IK of each line.
std::vector<BenchFamily> Families() {
  return {FakePickPlace(0),
          FakePickPlace(400),
          RealFamily("unstack", 0, "unstack_clear_then_place.py", 300),
          RealFamily("unstack", 0, "unstack_pick_buried.py", 1000),
          RealFamily("pyramid", 1, "pyramid_narrow_offset.py", 100),
          RealFamily("star", 1, "star_free.py", 2000, {}, "/planar"),
          RealFamily("star", 1, "star_free.py", 2000, {.embodied = true}, "/embodied")};
}

void RunFamily(benchmark::State& state, const BenchFamily& family) {
  CcspOptions o;
  o.budget = family.budget;
  o.threads = static_cast<int>(state.range(0));
  o.ground_batch = static_cast<int>(state.range(1));
  o.stop_at_first_feasible = family.stop_at_first_feasible;
  const Prepared prepared = family.make();
  const CcspProblem& problem = prepared.problem;
  std::int64_t samples = 0;
  std::int64_t evaluated = 0;
  std::int64_t batches = 0;
  std::int64_t actions = 0;  // simulated actions: first failing step + 1, or the plan's length
  double simulate_seconds = 0.0, ground_seconds = 0.0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    o.episode_seed = seed++;
    Result<CcspResult> r = SolveCcsp(problem, o);
    if (!r) {
      state.SkipWithError(r.error().ToString().c_str());
      return;
    }
    samples += r->samples_used;
    evaluated += r->timing.samples_evaluated;
    batches += r->timing.batches;
    simulate_seconds += r->timing.simulate_seconds;
    ground_seconds += r->timing.ground_seconds;
    for (const auto& [step, n] : r->statistics.failing_step_histogram) actions += (step + 1) * n;
    actions += r->statistics.feasible * static_cast<std::int64_t>(r->plan.size());
    benchmark::DoNotOptimize(r->modes.data());
  }
  state.SetItemsProcessed(samples);
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
  state.counters["samples_per_batch"] =
      batches > 0 ? static_cast<double>(evaluated) / static_cast<double>(batches) : 0.0;
  // The twin's share (reset + steps, wall clock summed over workers) and the grounding's, per
  // sample and per simulated action: compare trees whose samples do different amounts of work.
  const auto per = [](double total, std::int64_t n) {
    return n > 0 ? total / static_cast<double>(n) : 0.0;
  };
  state.counters["sim_us_per_sample"] = per(1e6 * simulate_seconds, samples);
  state.counters["ground_us_per_sample"] = per(1e6 * ground_seconds, samples);
  state.counters["actions_per_sample"] = per(static_cast<double>(actions), samples);
  state.counters["sim_us_per_action"] = per(1e6 * simulate_seconds, actions);
}

const bool kRegistered = [] {
  for (const BenchFamily& f : Families()) {
    benchmark::RegisterBenchmark(("BM_Ccsp/" + f.name).c_str(),
                                 [f](benchmark::State& s) { RunFamily(s, f); })
        ->ArgNames({"threads", "batch"})
        ->Args({1, 1})
        ->Args({2, 1})
        ->Args({1, 8})
        ->Args({2, 8})
        ->Args({1, 0})
        ->Args({2, 0})
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace ifl::ccsp

BENCHMARK_MAIN();
