// Worker start across long idle times (issue: a repair round never started when the model took
// longer than the start timeout): a spare worker spawned long before it is used is recognised
// as ready, whatever the start timeout; a spare that died while idle is replaced transparently.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "program/python_program.h"
#include "test_scene.h"

namespace ifl::program {
namespace {

constexpr const char* kProgram = R"(
def gen_plan(initial, x):
    return [Action("pick", [x, -0.5, 0.02])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.2, 0.2)}
)";

// A start timeout shorter than the idle time between two loads, yet long enough for a first
// start on a loaded machine (each start is tried up to 3 times).
constexpr std::chrono::milliseconds kStartTimeout{5'000};

RuntimeOptions ShortStartTimeout(WorkerStart start) {
  RuntimeOptions options = testing::TestOptions();
  options.limits.start_timeout = kStartTimeout;
  options.keep_spare_worker = true;
  options.start = start;
  return options;
}

void ExpectGrounds(PythonProgram& program) {
  auto plan = program.GroundDetailed(testing::MidParams(program.domain()), 1);
  ASSERT_TRUE(plan.has_value()) << plan.error().FeedbackText();
  EXPECT_EQ(plan->size(), 1u);
}

// The state letter of /proc/<pid>/stat ('R', 'S', 'Z', ...), or '?'.
char ProcessState(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  return close == std::string::npos || close + 2 >= text.size() ? '?' : text[close + 2];
}

class WorkerStartTest : public ::testing::TestWithParam<WorkerStart> {};

TEST_P(WorkerStartTest, ASpareIdleLongerThanTheStartTimeoutIsStillUsed) {
  ProgramRuntime runtime(ShortStartTimeout(GetParam()));
  auto first = runtime.LoadCode(kProgram, testing::UnstackApi());
  ASSERT_TRUE(first.has_value()) << first.error().FeedbackText();
  ExpectGrounds(**first);
  const pid_t spare = runtime.spare_pid();
  ASSERT_GT(spare, 0);
  // The model thinks for longer than the whole start timeout before the next program arrives.
  std::this_thread::sleep_for(kStartTimeout + std::chrono::milliseconds(1'000));
  auto second = runtime.LoadCode(kProgram, testing::UnstackApi());
  ASSERT_TRUE(second.has_value()) << second.error().FeedbackText();
  EXPECT_EQ((*second)->WorkerPid(), spare) << "the spare worker was not the one used";
  ExpectGrounds(**second);
}

TEST_P(WorkerStartTest, ASpareKilledWhileIdleIsReplacedTransparently) {
  ProgramRuntime runtime(ShortStartTimeout(GetParam()));
  auto first = runtime.LoadCode(kProgram, testing::UnstackApi());
  ASSERT_TRUE(first.has_value()) << first.error().FeedbackText();
  const pid_t spare = runtime.spare_pid();
  ASSERT_GT(spare, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(kill(spare, SIGKILL), 0);
  // The spare died while idle (long before the next program): wait until it is a zombie.
  for (int i = 0; i < 500 && ProcessState(spare) != 'Z'; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(ProcessState(spare), 'Z');
  auto second = runtime.LoadCode(kProgram, testing::UnstackApi());
  ASSERT_TRUE(second.has_value()) << second.error().FeedbackText();
  EXPECT_NE((*second)->WorkerPid(), spare);
  ExpectGrounds(**second);
}

// Issue 16's stress: several runtimes (episodes) loading programs at once, each forking its
// workers, while busy threads oversubscribe the CPU. Every load gets a worker that grounds;
// none reports "worker did not start". CI-sized: 4 runtimes x 4 loads (2 with fork + exec).
TEST_P(WorkerStartTest, ConcurrentRuntimesUnderACpuHogAllStartTheirWorkers) {
  const int loads = GetParam() == WorkerStart::kZygote ? 4 : 2;
  constexpr int kRuntimes = 4;
  std::atomic<bool> stop{false};
  std::vector<std::jthread> hogs;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  // One busy thread per core: with the workers' own work, the CPU is oversubscribed about
  // twice (more would starve the tests ctest runs beside this one).
  for (unsigned i = 0; i < cores; ++i) {
    hogs.emplace_back([&stop] {
      volatile double sink = 0.0;
      while (!stop.load(std::memory_order_relaxed)) sink = sink + 1.0;
    });
  }
  std::atomic<int> loaded{0};
  std::vector<std::string> failures(kRuntimes);
  {
    std::vector<std::jthread> episodes;
    for (int r = 0; r < kRuntimes; ++r) {
      episodes.emplace_back([&, r] {
        RuntimeOptions options = testing::TestOptions();
        options.start = GetParam();
        ProgramRuntime runtime(options);
        for (int k = 0; k < loads; ++k) {
          auto program = runtime.LoadCode(kProgram, testing::UnstackApi());
          if (!program) {
            failures[std::size_t(r)] += program.error().FeedbackText() + "; ";
            continue;
          }
          auto plan = (*program)->GroundDetailed(testing::MidParams((*program)->domain()), 1);
          if (!plan) {
            failures[std::size_t(r)] += plan.error().FeedbackText() + "; ";
            continue;
          }
          ++loaded;
        }
      });
    }
  }
  stop = true;
  for (int r = 0; r < kRuntimes; ++r) EXPECT_EQ(failures[std::size_t(r)], "") << "runtime " << r;
  EXPECT_EQ(loaded.load(), kRuntimes * loads);
}

INSTANTIATE_TEST_SUITE_P(Start, WorkerStartTest,
                         ::testing::Values(WorkerStart::kZygote, WorkerStart::kExec),
                         [](const ::testing::TestParamInfo<WorkerStart>& p) {
                           return p.param == WorkerStart::kZygote ? "Zygote" : "Exec";
                         });

}  // namespace
}  // namespace ifl::program
