// YCB through CCSP: the cost of a GraspSampler(object) draw (ycb::GraspSampler via the
// simulator's grasp source, as CCSP calls it) and of one feasible pick + place sample solved by
// SolveCcsp on the YCB-Stacking scene (grasp draw + twin pick + place with settle), with the
// program in C++ (no sandbox) and as the Python fixture in the sandbox. Per-sample costs are
// reported as the counter ms_per_sample (CPU-independent of thread count: threads = 1). The
// *Meshes variants build the objects from the generated google_16k stand-ins (--ycb-dir).
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "ccsp/ccsp_solver.h"
#include "ccsp/parameter_sampling.h"
#include "core/check.h"
#include "core/json.h"
#include "domains/task_catalog.h"
#include "fake_world.h"
#include "program/python_program.h"
#include "sim/simulator.h"
#include "ycb_standin_meshes.h"

namespace ifl::ccsp {
namespace {

// The generated stand-ins for the six google_16k meshes (≈ 30k triangles each), written once
// to a temporary folder; their convex pieces are cached beside them.
const std::string& StandInDir() {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() /
                   fmt::format("ifl_bench_ycb_standins_{}", ::getpid());
    const Status written = ycb_standin::WriteStandInDataset(d);
    IFL_CHECK(written.has_value(), "{}", written.error().ToString());
    ::setenv("IFL_YCB_PIECE_CACHE", (d / "pieces").c_str(), 1);
    return d.string();
  }();
  return dir;
}

std::unique_ptr<domains::TaskInstance> Stacking(bool meshes = false) {
  auto inst = domains::MakeInstance(
      "ycb-stacking", 1, domains::InstanceOptions{.ycb_mesh_dir = meshes ? StandInDir() : ""});
  IFL_CHECK(inst.has_value(), "{}", inst.error().ToString());
  return std::move(*inst);
}

// The stacking fixture's plan in C++: the strawberry (object_0) onto the can (object_1).
Result<Plan> StrawberryOnCan(const domains::ProgramApi& api, const program::ParameterVector& v) {
  const Json& objects = api.initial_state["objects"];
  const Json& top = objects[0];
  const Json& base = objects[1];
  const Pose target =
      Pose::FromXyzRpy(base["pose"][0].get<double>() + std::get<double>(v[1]),
                       base["pose"][1].get<double>() + std::get<double>(v[2]),
                       base["pose"][2].get<double>() + base["top_offset"].get<double>() +
                           top["bottom_offset"].get<double>(),
                       0, 0, std::get<double>(v[3]));
  return Plan{Action{"pick", {std::string("object_0"), v[0]}},
              Action{"place", {std::string("object_0"), v[0], target}}};
}

const program::ParameterDomain kDomain{{"grasp", program::GraspSampler{"object_0"}},
                                       {"dx", program::ContinuousSampler{-0.01, 0.01}},
                                       {"dy", program::ContinuousSampler{-0.01, 0.01}},
                                       {"yaw", program::ContinuousSampler{-3.14159, 3.14159}}};

void GraspDraws(benchmark::State& state, bool meshes) {
  const auto inst = Stacking(meshes);
  auto sim = inst->MakeSimulator();
  const program::ParameterDomain domain{
      {"g", program::GraspSampler{fmt::format("object_{}", state.range(0))}}};
  std::uint64_t i = 0;
  std::int64_t failed = 0;
  for (auto _ : state) {
    Rng rng = Rng::Derive({1, 0, i++});
    DrawnParameters d = DrawParameters(domain, rng, sim->grasp_source());
    failed += static_cast<std::int64_t>(d.grasp_failures.size());
    benchmark::DoNotOptimize(d.values.data());
  }
  // Draws that found no holding grasp in 400 tries (reported as "Infeasible grasp").
  state.counters["failed_fraction"] =
      static_cast<double>(failed) / static_cast<double>(std::max<std::uint64_t>(1, i));
}
void BM_GraspDrawThroughCcsp(benchmark::State& state) { GraspDraws(state, false); }
BENCHMARK(BM_GraspDrawThroughCcsp)
    ->ArgName("object")
    ->DenseRange(0, 5)
    ->Unit(benchmark::kMicrosecond);

// The same draws with the objects built from the stand-in meshes' convex pieces (--ycb-dir).
void BM_GraspDrawThroughCcspMeshes(benchmark::State& state) { GraspDraws(state, true); }
BENCHMARK(BM_GraspDrawThroughCcspMeshes)
    ->ArgName("object")
    ->DenseRange(0, 5)
    ->Unit(benchmark::kMicrosecond);

void RunSolve(benchmark::State& state, const CcspProblem& problem) {
  CcspOptions o;
  o.budget = 20;
  o.stop_at_first_feasible = false;
  std::int64_t samples = 0, feasible = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    o.episode_seed = seed++;
    Result<CcspResult> r = SolveCcsp(problem, o);
    if (!r) {
      state.SkipWithError(r.error().ToString().c_str());
      return;
    }
    samples += r->samples_used;
    feasible += r->statistics.feasible;
  }
  state.counters["feasible_fraction"] =
      static_cast<double>(feasible) / static_cast<double>(std::max<std::int64_t>(1, samples));
  state.counters["samples"] = static_cast<double>(samples);
  state.SetItemsProcessed(samples);
}

void PickPlaceCpp(benchmark::State& state, bool meshes) {
  const auto inst = Stacking(meshes);
  const domains::ProgramApi api = inst->MakeProgramApi();
  CcspProblem p;
  p.make_simulator = [&inst] { return inst->MakeSimulator(); };
  p.make_grounder = [&api] {
    return std::make_unique<testing::FakeProgramGrounder>(
        kDomain, [&api](const program::ParameterVector& v, std::uint64_t) {
          return StrawberryOnCan(api, v);
        });
  };
  RunSolve(state, p);
}
void BM_PickPlaceSampleCpp(benchmark::State& state) { PickPlaceCpp(state, false); }
BENCHMARK(BM_PickPlaceSampleCpp)->Unit(benchmark::kMillisecond);
void BM_PickPlaceSampleCppMeshes(benchmark::State& state) { PickPlaceCpp(state, true); }
BENCHMARK(BM_PickPlaceSampleCppMeshes)->Unit(benchmark::kMillisecond);

void BM_PickPlaceSampleSandbox(benchmark::State& state) {
  const auto inst = Stacking();
  const domains::ProgramApi api = inst->MakeProgramApi();
  // A path built with operator/ (GCC 12 warns falsely, -Warray-bounds, on a std::string
  // concatenation here).
  auto code = ReadFile(std::filesystem::path(IFL_SOURCE_DIR) / "tests/data/programs" /
                       "ycb_stacking.fixture.py");
  IFL_CHECK(code.has_value(), "{}", code.error().ToString());
  program::ProgramRuntime runtime;
  auto loaded = runtime.LoadCode(*code, api);
  IFL_CHECK(loaded.has_value(), "{}", loaded.error().ToError().ToString());
  program::Grounder* g = loaded->get();
  struct Borrowed final : program::Grounder {
    explicit Borrowed(program::Grounder& x) : x_(x) {}
    const program::ParameterDomain& domain() const override { return x_.domain(); }
    Result<Plan> Ground(const program::ParameterVector& p, std::uint64_t s) override {
      return x_.Ground(p, s);
    }
    program::Grounder& x_;
  };
  CcspProblem p;
  p.make_simulator = [&inst] { return inst->MakeSimulator(); };
  p.make_grounder = [g] { return std::make_unique<Borrowed>(*g); };
  RunSolve(state, p);
}
BENCHMARK(BM_PickPlaceSampleSandbox)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ifl::ccsp

BENCHMARK_MAIN();
