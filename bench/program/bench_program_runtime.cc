// Costs of the sandboxed program runtime: grounding a 6-action plan (paper Figure 5) in
// batches and one call at a time, and starting a worker until it is ready, both by fork +
// exec (interpreter + numpy + lockdown) and forked from the zygote (lockdown only). Reports
// the workers' resident and private memory and the zygote's. BM_WorkerStartOversubscribed
// starts zygote workers while 2 × nproc CPU hog threads run (issue 16: p99 ≤ 1 s).
#include <benchmark/benchmark.h>
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include "core/rng.h"
#include "domains/blocks/program_api.h"
#include "program/python_program.h"
#include "program/worker_zygote.h"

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

// Private (not shared with the zygote or other processes) memory of `pid`, bytes.
double PrivateBytes(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/smaps_rollup");
  std::string key;
  double kb = 0;
  while (in >> key) {
    std::uint64_t value = 0;
    if (key == "Private_Clean:" || key == "Private_Dirty:") {
      in >> value;
      kb += static_cast<double>(value);
    }
    std::string rest;
    std::getline(in, rest);
  }
  return kb * 1024.0;
}

// Arg 0: fork + exec; arg 1: forked from the zygote (started once, outside the timing).
void BM_WorkerStart(benchmark::State& state) {
  auto exe = FindWorkerExecutable();
  if (!exe) {
    state.SkipWithError(exe.error().message.c_str());
    return;
  }
  const SandboxLimits limits;
  std::shared_ptr<WorkerZygote> zygote;
  if (state.range(0) == 1) {
    zygote = std::make_shared<WorkerZygote>(*exe, limits.start_timeout);
    if (Status s = zygote->Start(); !s) {
      state.SkipWithError(s.error().message.c_str());
      return;
    }
  }
  double rss = 0;
  double priv = 0;
  double ready_ms = 0;
  for (auto _ : state) {
    WorkerProcess worker(*exe, limits, zygote);
    if (!worker.Spawn() || !worker.WaitReady() || worker.from_zygote() != (zygote != nullptr)) {
      state.SkipWithError("worker did not start as asked");
      break;
    }
    ready_ms += static_cast<double>(worker.start_time().count()) / 1000.0;
    state.PauseTiming();
    rss = static_cast<double>(worker.ResidentBytes()) / (1024.0 * 1024.0);
    priv = PrivateBytes(worker.pid()) / (1024.0 * 1024.0);
    worker.Kill();
    state.ResumeTiming();
  }
  state.SetLabel(zygote ? "zygote fork" : "fork+exec");
  state.counters["spawn_to_ready_ms"] = ready_ms / static_cast<double>(state.iterations());
  state.counters["worker_rss_MB"] = rss;
  state.counters["worker_private_MB"] = priv;
  if (zygote) {
    state.counters["zygote_rss_MB"] = static_cast<double>(zygote->ResidentBytes()) / (1 << 20);
  }
}
BENCHMARK(BM_WorkerStart)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(10);

// Zygote worker starts (spawn until ready) while `factor` × nproc threads spin on the CPU
// (started before and stopped after the timed loop, by the benchmark): the p50, p99 and
// maximum start latency over the iterations, and how many hogs ran.
void BM_WorkerStartOversubscribed(benchmark::State& state) {
  auto exe = FindWorkerExecutable();
  if (!exe) {
    state.SkipWithError(exe.error().message.c_str());
    return;
  }
  const SandboxLimits limits;
  auto zygote = std::make_shared<WorkerZygote>(*exe, limits.start_timeout);
  if (Status s = zygote->Start(); !s) {
    state.SkipWithError(s.error().message.c_str());
    return;
  }
  const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
  const auto hogs = static_cast<unsigned>(state.range(0)) * cpus;
  std::atomic<bool> stop{false};
  std::vector<std::thread> threads;
  for (unsigned i = 0; i < hogs; ++i) {
    threads.emplace_back([&stop] {
      volatile std::uint64_t x = 0;
      while (!stop.load(std::memory_order_relaxed)) x = x + 1;
    });
  }
  std::vector<double> ms;
  for (auto _ : state) {
    WorkerProcess worker(*exe, limits, zygote);
    if (!worker.Spawn() || !worker.WaitReady() || !worker.from_zygote()) {
      state.SkipWithError("worker did not start from the zygote");
      break;
    }
    ms.push_back(static_cast<double>(worker.start_time().count()) / 1000.0);
    state.PauseTiming();
    worker.Kill();
    state.ResumeTiming();
  }
  stop = true;
  for (auto& t : threads) t.join();
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  auto quantile = [&](double q) {
    const auto i = static_cast<std::size_t>(q * static_cast<double>(ms.size() - 1) + 0.5);
    return ms[std::min(i, ms.size() - 1)];
  };
  state.SetLabel(fmt::format("{} hog threads on {} cpus", hogs, cpus));
  state.counters["hogs"] = static_cast<double>(hogs);
  state.counters["p50_ms"] = quantile(0.50);
  state.counters["p99_ms"] = quantile(0.99);
  state.counters["max_ms"] = ms.back();
}
BENCHMARK(BM_WorkerStartOversubscribed)
    ->Arg(0)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(200)
    ->UseRealTime();

}  // namespace
}  // namespace ifl::program

BENCHMARK_MAIN();
