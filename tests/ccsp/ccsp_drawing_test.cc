// CCSP on drawing task instances: the real sandboxed Python runtime with the drawing program
// API, and the planar and embodied drawing twins. The programs are hand-written fixtures in
// tests/data/programs (not model output); the narrow-gap scenes are built here.
#include <fmt/core.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "ccsp/task_problem.h"
#include "core/check.h"
#include "core/json.h"
#include "domains/drawing/drawing_instance.h"
#include "domains/task_catalog.h"
#include "program_fixtures.h"

namespace ifl::ccsp {
namespace {

using ::testing::HasSubstr;

std::string CcspDrawingFixture(const std::string& name) { return testing::ProgramFixture(name); }
using testing::LoadedMachineOptions;

std::unique_ptr<TaskProblem> CcspDrawingMake(const std::string& task, std::uint64_t seed,
                                             const std::string& program, bool embodied = false) {
  auto p = TaskProblem::ForTask(task, seed, CcspDrawingFixture(program), {.embodied = embodied},
                                LoadedMachineOptions());
  IFL_CHECK(p.has_value(), "{}", p.error().ToString());
  return std::move(*p);
}

// The star task on a hand-made scene.
std::unique_ptr<TaskProblem> MakeOnScene(drawing::TurtleState scene, const std::string& program) {
  auto p = TaskProblem::Create(
      drawing::MakeDrawingInstance(drawing::DrawingGoal::kStar, std::move(scene), 0, {}),
      CcspDrawingFixture(program), LoadedMachineOptions());
  IFL_CHECK(p.has_value(), "{}", p.error().ToString());
  return std::move(*p);
}

Json CcspDrawingWithoutTiming(const CcspResult& r) {
  Json j = ToJson(r);
  j.erase("timing");
  return j;
}

CcspResult CcspDrawingSolve(TaskProblem& p, const CcspOptions& options) {
  auto r = SolveCcsp(p.Problem(), options);
  IFL_CHECK(r.has_value(), "{}", r.error().ToString());
  return std::move(*r);
}

double Cx(const CcspResult& r) {
  IFL_CHECK(!r.values.empty(), "no values");
  return std::get<double>(r.values[0]);
}

TEST(CcspDrawingTest, TheProblemUsesTheDrawingApiAndTheTasksBudget) {
  auto p = CcspDrawingMake("star", 1, "star_free.py");
  EXPECT_EQ(p->info().domain, "drawing");
  EXPECT_EQ(p->api().domain, "drawing");
  EXPECT_THAT(p->api().python_source, HasSubstr("class TurtleState"));
  EXPECT_EQ(p->DefaultBudget(), 10000);
  ASSERT_EQ(p->domain().size(), 4u);
  EXPECT_EQ(p->domain()[0].name, "cx");
  EXPECT_EQ(p->domain()[3].name, "rotation");
}

// The star with free centre, radius and rotation: a mix of feasible stars, obstacle cuts and
// lines off the canvas, all identical for 1, 2 and 4 threads and for batched grounding: one
// call per round trip, 16, and the adaptive batch (which groups many calls on this cheap twin).
TEST(CcspDrawingTest, SameResultsAndCountsFor1To4Threads) {
  auto p = CcspDrawingMake("star", 1, "star_free.py");
  for (bool stop : {true, false}) {
    CcspOptions options;
    options.budget = 240;
    options.stop_at_first_feasible = stop;
    options.episode_seed = 11;
    options.top_k = 3;
    options.threads = 1;
    options.ground_batch = 1;
    const CcspResult one = CcspDrawingSolve(*p, options);
    EXPECT_EQ(one.timing.batches, one.timing.samples_evaluated);
    const Json expected = CcspDrawingWithoutTiming(one);
    ASSERT_TRUE(one.feasible) << one.Feedback();
    if (!stop) {
      const CcspStatistics& s = one.statistics;
      EXPECT_EQ(s.samples, 240);
      EXPECT_GT(s.feasible, 0);
      EXPECT_GT(s.violating, 0);
      EXPECT_EQ(s.feasible + s.violating, 240);
      EXPECT_GT(s.by_kind.at("collision"), 0);
      EXPECT_GT(s.by_kind.at("out_of_bounds"), 0);
    } else {
      EXPECT_EQ(one.samples_used, *one.solution_index + 1);
    }
    for (int threads : {1, 2, 4}) {
      for (int batch : {0, 16}) {
        options.threads = threads;
        options.ground_batch = batch;
        auto q =
            CcspDrawingMake("star", 1, "star_free.py");  // fresh workers for every thread count
        const CcspResult r = CcspDrawingSolve(*q, options);
        EXPECT_EQ(r.timing.threads, threads);
        if (batch == 0 && !stop && threads == 1) {
          // A Python round trip costs several times a planar star sample.
          EXPECT_LT(2 * r.timing.batches, r.timing.samples_evaluated);
        }
        EXPECT_EQ(CcspDrawingWithoutTiming(r), expected)
            << "threads=" << threads << " batch=" << batch << " stop=" << stop;
      }
    }
  }
}

// With the default pen heights every canvas point is reachable (docs/drawing.md), so the
// embodied twin rejects exactly what the planar one rejects; at 2 threads as well.
TEST(CcspDrawingTest, EmbodiedTwinAgreesWithThePlanarOneOnAReachableCanvas) {
  CcspOptions options;
  options.budget = 120;
  options.stop_at_first_feasible = false;
  options.episode_seed = 3;
  auto planar = CcspDrawingMake("star", 2, "star_free.py");
  const Json expected = CcspDrawingWithoutTiming(CcspDrawingSolve(*planar, options));
  for (int threads : {1, 2}) {
    options.threads = threads;
    auto embodied = CcspDrawingMake("star", 2, "star_free.py", /*embodied=*/true);
    const CcspResult r = CcspDrawingSolve(*embodied, options);
    EXPECT_EQ(r.statistics.by_kind.count("ik_failure"), 0u);
    EXPECT_EQ(CcspDrawingWithoutTiming(r), expected) << "threads=" << threads;
  }
}

// star_slide.py: a radius-20 star at height 50 whose centre x is sampled over [0, 100].
// Its corners 1 and 4, at x = cx -/+ 19.02 and y = 56.18, are its points nearest to two
// radius-5 obstacles at that height, so with obstacles at xl and xr it is clear of both
// (clearance radius + 1 = 6) exactly for xl + 25.02 < cx < xr - 25.02.
drawing::TurtleState GapScene(double xl, double xr) {
  drawing::TurtleState s;
  s.obstacles.push_back({"obstacle_0", xl, 56.18, 5.0, "blue"});
  s.obstacles.push_back({"obstacle_1", xr, 56.18, 5.0, "red"});
  return s;
}

constexpr double kHalfWidth = 19.02;  // 20 cos 18°
constexpr double kClearance = 6.0;    // radius 5 + the twin's margin 1

// The gap (49.02, 50.98) is 2 % of the sampled range.
TEST(CcspDrawingTest, ANarrowFeasibleGapIsFound) {
  auto p = MakeOnScene(GapScene(24.0, 76.0), "star_slide.py");
  CcspOptions options;
  options.budget = 1000;
  options.episode_seed = 5;
  const CcspResult r = CcspDrawingSolve(*p, options);
  ASSERT_TRUE(r.feasible) << r.Feedback();
  EXPECT_EQ(r.Feedback(), "");
  EXPECT_EQ(r.samples_used, *r.solution_index + 1);
  EXPECT_GT(Cx(r), 24.0 + kClearance + kHalfWidth);
  EXPECT_LT(Cx(r), 76.0 - kClearance - kHalfWidth);
  ASSERT_EQ(r.plan.size(), 5u);
  // Every sample before the solution was rejected.
  EXPECT_EQ(r.statistics.violating, r.samples_used - 1);

  auto e = p->Execute(r.plan);
  ASSERT_TRUE(e.has_value()) << e.error().ToString();
  EXPECT_EQ(ViolationCount(*e), 0);
  EXPECT_EQ(e->executed_actions, 5);
  EXPECT_TRUE(e->goal.met) << e->goal.reason;

  // Over the whole budget every passing sample lies in the gap.
  options.stop_at_first_feasible = false;
  const CcspResult all = CcspDrawingSolve(*p, options);
  const ParameterSummary& cx = all.statistics.parameters.at(0);
  ASSERT_EQ(cx.name, "cx");
  ASSERT_TRUE(cx.passing.numeric.has_value());
  EXPECT_EQ(cx.passing.count, all.statistics.feasible);
  EXPECT_GT(cx.passing.numeric->min, 49.02);
  EXPECT_LT(cx.passing.numeric->max, 50.98);
  EXPECT_GE(all.statistics.feasible, 5);  // about 20 expected
  EXPECT_LE(all.statistics.feasible, 45);
}

// With the obstacles 2 units closer the gap closes: every sample fails and the feedback names
// the obstacles and the canvas edges in the protocol's mode format.
TEST(CcspDrawingTest, AClosedGapIsReportedWithItsModes) {
  const double xl = 25.0, xr = 75.0;
  auto p = MakeOnScene(GapScene(xl, xr), "star_slide.py");
  CcspOptions options;
  options.budget = 600;
  options.episode_seed = 5;
  options.top_k = 50;  // per-mode parameter summaries for every mode
  const CcspResult r = CcspDrawingSolve(*p, options);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.samples_used, 600);
  EXPECT_EQ(r.statistics.feasible, 0);
  EXPECT_EQ(r.statistics.violating, 600);
  std::int64_t histogram = 0;
  for (const auto& [step, n] : r.statistics.failing_step_histogram) histogram += n;
  EXPECT_EQ(histogram, 600);

  const std::regex mode_re(
      "Step [0-4], Action draw_line, Violation: (obstacle_[01]|[xy] coordinate (below "
      "environment minimum of 0|above environment maximum of 100))");
  bool hit0 = false, hit1 = false;
  ASSERT_FALSE(r.modes.empty());
  for (const ViolationMode& m : r.modes) {
    EXPECT_TRUE(std::regex_match(m.Text(), mode_re)) << m.Text();
    hit0 |= m.message == "obstacle_0";
    hit1 |= m.message == "obstacle_1";
  }
  EXPECT_TRUE(hit0);
  EXPECT_TRUE(hit1);

  // A star cuts an obstacle only when it reaches within 6 of its centre: obstacle_0 needs
  // cx <= xl + 25.02, obstacle_1 needs cx >= xr - 25.02. The samples of each mode agree.
  const ParameterSummary& cx = r.statistics.parameters.at(0);
  ASSERT_EQ(cx.by_mode.size(), r.modes.size());
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    ASSERT_EQ(cx.by_mode[i].first, r.modes[i].Text());
    const ValueSummary& v = cx.by_mode[i].second;
    EXPECT_EQ(v.count, r.modes[i].count);
    ASSERT_TRUE(v.numeric.has_value());
    if (r.modes[i].message == "obstacle_0") {
      EXPECT_LE(v.numeric->max, xl + kClearance + kHalfWidth + 1e-6) << r.modes[i].Text();
    }
    if (r.modes[i].message == "obstacle_1") {
      EXPECT_GE(v.numeric->min, xr - kClearance - kHalfWidth - 1e-6) << r.modes[i].Text();
    }
  }

  // The feedback is the top two modes, one line each, as the paper prints them.
  const std::string feedback = r.Feedback();
  ASSERT_GE(r.modes.size(), 2u);
  EXPECT_EQ(feedback, fmt::format("{} occurrences: {}\n{} occurrences: {}\n", r.modes[0].count,
                                  r.modes[0].Text(), r.modes[1].count, r.modes[1].Text()));
  EXPECT_GE(r.modes[0].count, r.modes[1].count);
}

TEST(CcspDrawingTest, ABlocksProgramIsALoadErrorOnTheDrawingApi) {
  // Its gen_plan is annotated with RavenBelief, which the drawing API does not define.
  auto p = TaskProblem::ForTask("star", 1, CcspDrawingFixture("unstack_pick_buried.py"), {},
                                LoadedMachineOptions());
  ASSERT_FALSE(p.has_value());
  EXPECT_THAT(p.error().ToString(), HasSubstr("RavenBelief"));
}

}  // namespace
}  // namespace ifl::ccsp
