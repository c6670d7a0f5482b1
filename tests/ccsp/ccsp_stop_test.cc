// A CCSP round stops early, as one program error, after a run of consecutive gen_plan timeouts
// (deterministically: the same stop at any thread count and batch size) or when its wall-clock
// budget runs out.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "ccsp/ccsp_solver.h"
#include "fake_world.h"
#include "program/program_error.h"

namespace ifl::ccsp {
namespace {

namespace fake = ::ifl::ccsp::testing;
using program::ContinuousSampler;
using program::ParameterDomain;

Error Timeout() {
  return program::ProgramError{program::ProgramErrorKind::kTimeout,
                               "gen_plan did not return within 2 s", "", 0}
      .ToError();
}

// pick the block at (0, -0.5) and place it at (x, y); with no stable region nothing is ever
// feasible, so only the stop rules end a round early.
CcspProblem Problem(fake::FakeProgramGrounder::Program program) {
  CcspProblem p;
  fake::FakeTable table;
  table.blocks = {{"object_2", 0.0, -0.5, 0.02}};
  table.stable_regions = std::vector<fake::Rect>{};
  p.make_simulator = [table] { return std::make_unique<fake::FakeTableSimulator>(table); };
  p.make_grounder = [program] {
    return std::make_unique<fake::FakeProgramGrounder>(
        ParameterDomain{{"x", ContinuousSampler{-0.3, 0.3}}, {"y", ContinuousSampler{-0.8, -0.2}}},
        program);
  };
  return p;
}

// Times out when x > 0.1 (a third of the samples): runs of 3 happen, but not at once.
Result<Plan> SometimesLoops(const program::ParameterVector& p, std::uint64_t) {
  const double x = std::get<double>(p[0]);
  if (x > 0.1) return std::unexpected(Timeout());
  return fake::PickPlace(0.0, -0.5, x, std::get<double>(p[1]));
}

Json CcspStopDeterministic(const CcspResult& r) {
  Json j = ToJson(r);
  j.erase("timing");
  return j;
}

CcspResult CcspStopSolve(const CcspProblem& p, const CcspOptions& o) {
  auto r = SolveCcsp(p, o);
  EXPECT_TRUE(r) << r.error().ToString();
  return r ? *std::move(r) : CcspResult{};
}

TEST(CcspStopTest, ALoopingGenPlanStopsTheRoundAfterThreeTimeouts) {
  std::atomic<int> calls{0};
  const CcspProblem p = Problem([&calls](const program::ParameterVector&, std::uint64_t) {
    ++calls;
    return Result<Plan>(std::unexpected(Timeout()));
  });
  CcspOptions o;
  o.budget = 1000;
  // One call per claim, so the calls made are the samples counted. (The adaptive batch claims 8
  // at once from a grounder that reports no cost, as this fake does; a sandboxed program whose
  // calls time out reports 2 s a call and is claimed one sample at a time.)
  o.ground_batch = 1;
  const CcspResult r = CcspStopSolve(p, o);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.samples_used, 3);
  EXPECT_EQ(calls.load(), 3);
  EXPECT_NE(r.stopped.find("3 consecutive samples (0 to 2)"), std::string::npos) << r.stopped;
  ASSERT_EQ(r.modes.size(), 1u);
  EXPECT_EQ(r.modes[0].count, 3);
  EXPECT_TRUE(r.Feedback().starts_with(r.stopped)) << r.Feedback();
  EXPECT_EQ(ToJson(r).value("stopped", ""), r.stopped);
}

TEST(CcspStopTest, TheStopIsTheFirstRunOfTimeoutsAtAnyThreadCountAndBatch) {
  const CcspProblem p = Problem(SometimesLoops);
  CcspOptions o;
  o.budget = 400;
  o.episode_seed = 5;
  const CcspResult one = CcspStopSolve(p, o);
  ASSERT_FALSE(one.stopped.empty());
  ASSERT_GT(one.samples_used, 3);  // not at once: the window search matters
  for (const int threads : {2, 4}) {
    for (const int batch : {1, 3}) {
      o.threads = threads;
      o.ground_batch = batch;
      EXPECT_EQ(CcspStopDeterministic(CcspStopSolve(p, o)), CcspStopDeterministic(one))
          << threads << " threads, batch " << batch;
    }
  }
  // It is the first such run: a budget ending just before its last sample never stops, and
  // without the rule the whole budget runs.
  o.threads = 1;
  o.ground_batch = 1;
  o.budget = one.samples_used - 1;
  EXPECT_TRUE(CcspStopSolve(p, o).stopped.empty());
  o.budget = 400;
  o.max_consecutive_timeouts = 0;
  const CcspResult all = CcspStopSolve(p, o);
  EXPECT_TRUE(all.stopped.empty());
  EXPECT_EQ(all.samples_used, 400);
}

TEST(CcspStopTest, TheWallClockBudgetStopsASlowRound) {
  const CcspProblem p = Problem([](const program::ParameterVector& v, std::uint64_t) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return Result<Plan>(fake::PickPlace(0.0, -0.5, std::get<double>(v[0]), std::get<double>(v[1])));
  });
  CcspOptions o;
  o.budget = 1000;
  o.round_seconds = 0.2;
  const auto t0 = std::chrono::steady_clock::now();
  const CcspResult r = CcspStopSolve(p, o);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  EXPECT_FALSE(r.feasible);
  EXPECT_LT(r.samples_used, 1000);
  EXPECT_GT(r.samples_used, 0);
  EXPECT_NE(r.stopped.find("wall-clock budget of 0.2 s"), std::string::npos) << r.stopped;
  std::int64_t counted = 0;
  for (const ViolationMode& m : r.modes) counted += m.count;
  EXPECT_EQ(counted, r.samples_used);  // every counted sample was evaluated
}

TEST(CcspStopTest, NegativeStopOptionsAreRefused) {
  const CcspProblem p = Problem(SometimesLoops);
  CcspOptions o;
  o.max_consecutive_timeouts = -1;
  EXPECT_FALSE(SolveCcsp(p, o));
  o.max_consecutive_timeouts = 3;
  o.round_seconds = -1.0;
  EXPECT_FALSE(SolveCcsp(p, o));
}

}  // namespace
}  // namespace ifl::ccsp
