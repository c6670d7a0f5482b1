// Costs of the sandboxed program runtime: grounding a 6-action plan (paper Figure 5) in
// batches and one call at a time, and starting a worker (fork + exec + interpreter + numpy +
// lockdown). Reports the worker's resident memory.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "core/rng.h"
#include "domains/blocks/program_api.h"
#include "program/python_program.h"

namespace ifl::program {
namespace {

constexpr const char* kUnstack = R"(
def gen_plan(initial, x_clear1: float, y_clear1: float, x_clear2: float, y_clear2: float,
             x_offset: float, y_offset: float):
    plan = []
    block6 = initial.objects["object_6"]
    plan.append(Action("pick", block6.pose.point))
    plan.append(Action("place", [x_clear1, y_clear1, block6.pose.point[2]]))
    block5 = initial.objects["object_5"]
    plan.append(Action("pick", block5.pose.point))
    plan.append(Action("place", [x_clear2, y_clear2, block5.pose.point[2]]))
    block4 = initial.objects["object_4"]
    plan.append(Action("pick", block4.pose.point))
    bowl7 = initial.objects["object_7"]
    x, y, z = bowl7.pose.point
    plan.append(Action("place", [x + x_offset, y + y_offset, z]))
    return plan

def gen_domain(initial):
    return {
        "x_clear1": ContinuousSampler(TABLE_BOUNDS[0][0], TABLE_BOUNDS[0][1]),
        "y_clear1": ContinuousSampler(TABLE_BOUNDS[1][0], TABLE_BOUNDS[1][1]),
        "x_clear2": ContinuousSampler(TABLE_BOUNDS[0][0], TABLE_BOUNDS[0][1]),
        "y_clear2": ContinuousSampler(TABLE_BOUNDS[1][0], TABLE_BOUNDS[1][1]),
        "x_offset": ContinuousSampler(-0.02, 0.02),
        "y_offset": ContinuousSampler(-0.02, 0.02),
    }
)";

domains::ProgramApi Api() {
  sim::Scene scene;
  auto add = [&](std::string name, sim::ObjectKind kind, std::string color, double z) {
    scene.objects.push_back({std::move(name),
                             kind,
                             std::move(color),
                             {0.5, 0.5, 0.5, 1.0},
                             Pose::FromXyzRpy(0.1, -0.5, z, 0, 0, 0)});
  };
  add("object_4", sim::ObjectKind::kBlock, "green", 0.02);
  add("object_5", sim::ObjectKind::kBlock, "teal", 0.06);
  add("object_6", sim::ObjectKind::kBlock, "yellow", 0.10);
  add("object_7", sim::ObjectKind::kBowl, "green", 0.03);
  return blocks::MakeProgramApi(scene);
}

std::vector<ParameterVector> Samples(const ParameterDomain& domain, std::size_t n) {
  Rng rng(42);
  std::vector<ParameterVector> out(n);
  for (auto& v : out) {
    for (const auto& spec : domain) {
      const auto& c = std::get<ContinuousSampler>(spec.sampler);
      v.emplace_back(rng.Uniform(c.min, c.max));
    }
  }
  return out;
}

// CPU seconds (user + system) the process `pid` has used, from /proc.
double ProcessCpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string f;
  double ticks = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14 || i == 15) ticks += std::stod(f);
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

void BM_GroundBatch(benchmark::State& state) {
  ProgramRuntime runtime(RuntimeOptions{.limits = {}, .worker = {}, .keep_spare_worker = false});
  auto program = runtime.LoadCode(kUnstack, Api());
  if (!program) {
    state.SkipWithError(program.error().FeedbackText().c_str());
    return;
  }
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto params = Samples((*program)->domain(), n);
  std::vector<std::uint64_t> seeds(n);
  for (std::size_t i = 0; i < n; ++i) seeds[i] = i;
  const double cpu_before = ProcessCpuSeconds((*program)->WorkerPid());
  for (auto _ : state) {
    auto plans = (*program)->GroundBatch(params, seeds);
    if (!plans.back() || plans.back()->size() != 6) state.SkipWithError("bad plan");
    benchmark::DoNotOptimize(plans);
  }
  const double calls = static_cast<double>(state.iterations()) * static_cast<double>(n);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["worker_cpu_us_per_call"] =
      1e6 * (ProcessCpuSeconds((*program)->WorkerPid()) - cpu_before) / calls;
  state.counters["worker_rss_MB"] =
      static_cast<double>((*program)->WorkerResidentBytes()) / (1024.0 * 1024.0);
}
BENCHMARK(BM_GroundBatch)->Arg(1)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_WorkerStart(benchmark::State& state) {
  auto exe = FindWorkerExecutable();
  if (!exe) {
    state.SkipWithError(exe.error().message.c_str());
    return;
  }
  double rss = 0;
  for (auto _ : state) {
    WorkerProcess worker(*exe, SandboxLimits{});
    if (!worker.Spawn() || !worker.WaitReady()) state.SkipWithError("worker did not start");
    rss = static_cast<double>(worker.ResidentBytes()) / (1024.0 * 1024.0);
  }
  state.counters["worker_rss_MB"] = rss;
}
BENCHMARK(BM_WorkerStart)->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace
}  // namespace ifl::program

BENCHMARK_MAIN();
