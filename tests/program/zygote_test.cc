// The worker fork server (program/worker_zygote.h): forked workers are the host's children and
// are replaced correctly after many kills, a dead zygote is replaced without disturbing live
// workers, results equal those of fork + exec workers, and a forked worker keeps none of the
// zygote's descriptors and cannot signal it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <set>
#include <sstream>

#include "program/python_program.h"
#include "program/worker_zygote.h"
#include "test_scene.h"

namespace ifl::program {
namespace {

constexpr const char* kGood = R"(
def gen_plan(initial, x):
    return [Action("pick", [x, -0.5, 0.02])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.2, 0.2)}
)";

RuntimeOptions Options(WorkerStart start) {
  RuntimeOptions options = testing::TestOptions();
  options.keep_spare_worker = false;
  options.start = start;
  return options;
}

pid_t ParentOf(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) return -1;
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string state;
  pid_t ppid = -1;
  fields >> state >> ppid;
  return ppid;
}

// True when `pid` is neither running nor an unreaped child of this process.
bool Gone(pid_t pid) {
  int status = 0;
  return waitpid(pid, &status, WNOHANG) < 0 && errno == ECHILD && kill(pid, 0) < 0;
}

TEST(Zygote, ManySequentialKillsAreReplacedByFreshForkedWorkers) {
  ProgramRuntime runtime(Options(WorkerStart::kZygote));
  auto program = runtime.LoadCode(kGood, testing::UnstackApi());
  ASSERT_TRUE(program.has_value()) << program.error().FeedbackText();
  std::set<pid_t> seen;
  constexpr int kRounds = 15;
  for (int round = 0; round < kRounds; ++round) {
    const pid_t pid = (*program)->WorkerPid();
    ASSERT_GT(pid, 0);
    EXPECT_TRUE((*program)->WorkerFromZygote()) << round;
    EXPECT_EQ(ParentOf(pid), getpid()) << "the host must be the worker's parent";
    EXPECT_TRUE(seen.insert(pid).second) << "pid " << pid << " served twice";
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    auto crashed = (*program)->GroundDetailed({0.1}, 1);
    ASSERT_FALSE(crashed.has_value()) << round;
    EXPECT_EQ(crashed.error().kind, ProgramErrorKind::kCrashed) << crashed.error().FeedbackText();
    auto plan = (*program)->GroundDetailed({0.05 * round / kRounds}, 1);
    ASSERT_TRUE(plan.has_value()) << round << ": " << plan.error().FeedbackText();
    EXPECT_EQ(*plan, (Plan{{"pick", {0.05 * round / kRounds, -0.5, 0.02}}}));
    EXPECT_TRUE(Gone(pid)) << "the killed worker " << pid << " was not reaped";
  }
  EXPECT_EQ((*program)->replacements(), kRounds);
  ASSERT_NE(runtime.zygote(), nullptr);
  EXPECT_EQ(runtime.zygote()->restarts(), 0);
}

TEST(Zygote, ADeadZygoteIsReplacedAndLiveWorkersAreUntouched) {
  ProgramRuntime runtime(Options(WorkerStart::kZygote));
  const domains::ProgramApi api = testing::UnstackApi();
  auto first = runtime.LoadCode(kGood, api);
  ASSERT_TRUE(first.has_value()) << first.error().FeedbackText();
  const pid_t worker = (*first)->WorkerPid();
  const pid_t zygote = runtime.zygote()->pid();
  ASSERT_GT(zygote, 0);
  ASSERT_EQ(kill(zygote, SIGKILL), 0);
  // The running worker is the host's child, not the zygote's: it keeps serving.
  auto plan = (*first)->GroundDetailed({0.1}, 1);
  ASSERT_TRUE(plan.has_value()) << plan.error().FeedbackText();
  EXPECT_EQ((*first)->WorkerPid(), worker);
  EXPECT_EQ((*first)->replacements(), 0);
  // The next start notices the dead zygote, reaps it and starts another.
  auto second = runtime.LoadCode(kGood, api);
  ASSERT_TRUE(second.has_value()) << second.error().FeedbackText();
  EXPECT_TRUE((*second)->WorkerFromZygote());
  EXPECT_EQ(runtime.zygote()->restarts(), 1);
  EXPECT_NE(runtime.zygote()->pid(), zygote);
  EXPECT_TRUE(Gone(zygote));
  // A worker replaced after the restart comes from the new zygote.
  ASSERT_EQ(kill(worker, SIGKILL), 0);
  EXPECT_FALSE((*first)->GroundDetailed({0.1}, 1).has_value());
  auto again = (*first)->GroundDetailed({0.15}, 1);
  ASSERT_TRUE(again.has_value()) << again.error().FeedbackText();
  EXPECT_EQ(*again, (Plan{{"pick", {0.15, -0.5, 0.02}}}));
  EXPECT_TRUE((*first)->WorkerFromZygote());
  EXPECT_EQ(ParentOf((*first)->WorkerPid()), getpid());
}

constexpr const char* kRandomised = R"(
import random

def gen_plan(initial, x: float, name: str):
    jitter = ContinuousSampler(-0.01, 0.01).sample()
    pick = DiscreteSampler(["a", "b", "c", "d"]).sample()
    r = random.random()
    n = float(np.random.rand())
    h = float(hash("object_4") % 100003)
    order = list({"red", "green", "blue", "teal", "yellow"})
    return [Action("pick", [x + jitter, r, n, h]), Action(name, [pick] + order)]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1), "name": DiscreteSampler(["place", "push"])}
)";

TEST(Zygote, ForkedWorkersGiveTheSameResultsAsExecWorkers) {
  ProgramRuntime zygote_runtime(Options(WorkerStart::kZygote));
  ProgramRuntime exec_runtime(Options(WorkerStart::kExec));
  const domains::ProgramApi api = testing::UnstackApi();
  auto forked = zygote_runtime.LoadCode(kRandomised, api);
  auto execed = exec_runtime.LoadCode(kRandomised, api);
  ASSERT_TRUE(forked.has_value()) << forked.error().FeedbackText();
  ASSERT_TRUE(execed.has_value()) << execed.error().FeedbackText();
  EXPECT_TRUE((*forked)->WorkerFromZygote());
  EXPECT_FALSE((*execed)->WorkerFromZygote());
  std::vector<ParameterVector> params;
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t i = 0; i < 40; ++i) {
    params.push_back(
        {0.004 * static_cast<double>(i) - 0.08, std::string(i % 3 ? "push" : "place")});
    seeds.push_back(500 + i % 7);
  }
  const auto a = (*forked)->GroundBatch(params, seeds);
  const auto b = (*execed)->GroundBatch(params, seeds);
  // A second forked worker (after a replacement) answers the same again.
  ASSERT_EQ(kill((*forked)->WorkerPid(), SIGKILL), 0);
  (void)(*forked)->GroundDetailed(params[0], seeds[0]);
  const auto c = (*forked)->GroundBatch(params, seeds);
  ASSERT_EQ(a.size(), params.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_TRUE(a[i].has_value()) << a[i].error().ToString();
    ASSERT_TRUE(b[i].has_value()) << b[i].error().ToString();
    ASSERT_TRUE(c[i].has_value()) << c[i].error().ToString();
    EXPECT_EQ(*a[i], *b[i]) << i;
    EXPECT_EQ(*a[i], *c[i]) << i;
  }
  EXPECT_NE(*a[0], *a[1]);  // the seeds matter
}

TEST(Zygote, AForkedWorkerHoldsOnlyItsOwnDescriptorsAndCannotSignalTheZygote) {
  ProgramRuntime runtime(Options(WorkerStart::kZygote));
  const domains::ProgramApi api = testing::UnstackApi();
  auto probe = runtime.LoadCode(R"(
import os

def gen_plan(initial):
    open_fds = []
    for fd in range(0, 256):
        try:
            os.fstat(fd)
            open_fds.append(float(fd))
        except OSError:
            pass
    return [Action("fds", open_fds)]

def gen_domain(initial):
    return {}
)",
                                api);
  ASSERT_TRUE(probe.has_value()) << probe.error().FeedbackText();
  auto fds = (*probe)->GroundDetailed({}, 0);
  ASSERT_TRUE(fds.has_value()) << fds.error().FeedbackText();
  // Requests (0), /dev/null (1, 2), responses (3): no control socket, no progress memfd.
  EXPECT_EQ(*fds, (Plan{{"fds", {0.0, 1.0, 2.0, 3.0}}}));

  const pid_t zygote = runtime.zygote()->pid();
  auto killer = runtime.LoadCode("import os\n\ndef gen_plan(initial):\n    os.kill(" +
                                     std::to_string(zygote) +
                                     ", 9)\n    return []\n\ndef gen_domain(initial):\n"
                                     "    return {}\n",
                                 api);
  ASSERT_TRUE(killer.has_value()) << killer.error().FeedbackText();
  auto result = (*killer)->GroundDetailed({}, 0);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().kind, ProgramErrorKind::kForbidden);
  EXPECT_EQ(kill(zygote, 0), 0) << "the zygote died";
  EXPECT_EQ(runtime.zygote()->pid(), zygote);
  EXPECT_EQ(runtime.zygote()->restarts(), 0);
}

}  // namespace
}  // namespace ifl::program
