// CCSP against the real sandboxed Python runtime and the MuJoCo twin, on blocks task
// instances of the catalog. The programs are hand-written fixtures in tests/data/programs (not
// model output). The drawing domain is in ccsp_drawing_test.cc.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "ccsp/task_problem.h"
#include "core/check.h"
#include "core/json.h"
#include "domains/task_catalog.h"
#include "domains/task_registry.h"

#include "program_fixtures.h"

namespace ifl::ccsp {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

std::string Fixture(const std::string& name) { return testing::ProgramFixture(name); }
using testing::LoadedMachineOptions;

std::unique_ptr<TaskProblem> Make(const std::string& task, std::uint64_t seed,
                                  const std::string& program) {
  auto p = TaskProblem::ForTask(task, seed, Fixture(program), {}, LoadedMachineOptions());
  IFL_CHECK(p.has_value(), "{}", p.error().ToString());
  return std::move(*p);
}

// The registry scene the catalog instance of a tabletop task is built on.
sim::Scene SceneOf(const std::string& task, std::uint64_t seed) {
  const domains::Task* t = domains::FindTask(task);
  IFL_CHECK(t != nullptr, "no task {}", task);
  auto scene = t->SceneForSeed(seed);
  IFL_CHECK(scene.has_value(), "{}", scene.error().ToString());
  return *scene;
}

// Executes a found plan; an infrastructure error fails the test.
domains::Outcome ExecutePlan(const TaskProblem& p, const Plan& plan) {
  auto e = p.Execute(plan);
  IFL_CHECK(e.has_value(), "{}", e.error().ToString());
  return *e;
}

Json WithoutTiming(const CcspResult& r) {
  Json j = ToJson(r);
  j.erase("timing");
  return j;
}

// The names of the blocks stacked on the green block of a scene.
std::set<std::string> BlocksAboveGreen(const sim::Scene& scene) {
  const sim::SceneObject* green = nullptr;
  for (const auto& o : scene.objects) {
    if (o.kind == sim::ObjectKind::kBlock && o.color == "green") green = &o;
  }
  IFL_CHECK(green != nullptr, "no green block");
  std::set<std::string> out;
  for (const auto& o : scene.objects) {
    if (&o == green || o.kind != sim::ObjectKind::kBlock) continue;
    const Vec3 d = o.pose.position - green->pose.position;
    if (std::abs(d.x()) < 0.02 && std::abs(d.y()) < 0.02 && d.z() > 0) out.insert(o.name);
  }
  return out;
}

TEST(CcspIntegrationTest, Figure5UnstackProgramFindsAPlanThatAchievesTheGoal) {
  auto p = Make("unstack", 0, "unstack_clear_then_place.py");
  const sim::Scene scene = SceneOf("unstack", 0);
  ASSERT_FALSE(BlocksAboveGreen(scene).empty());
  EXPECT_EQ(p->info().domain, "blocks");
  EXPECT_EQ(p->api().domain, "blocks");
  CcspOptions options;
  options.budget = 200;
  auto r = SolveCcsp(p->Problem(), options);
  ASSERT_TRUE(r.has_value()) << r.error().ToString();
  ASSERT_TRUE(r->feasible) << r->Feedback();
  EXPECT_EQ(r->samples_used, *r->solution_index + 1);
  EXPECT_EQ(r->plan.size(), 2 * BlocksAboveGreen(scene).size() + 2);
  EXPECT_EQ(r->Feedback(), "");
  const domains::Outcome e = ExecutePlan(*p, r->plan);
  EXPECT_EQ(ViolationCount(e), 0);
  EXPECT_EQ(e.executed_actions, int(r->plan.size()));
  EXPECT_TRUE(e.goal.met) << e.goal.reason;
}

TEST(CcspIntegrationTest, PickingTheBuriedBlockFailsWithFeedbackNamingTheBlocksAbove) {
  auto p = Make("unstack", 0, "unstack_pick_buried.py");
  const std::set<std::string> above = BlocksAboveGreen(SceneOf("unstack", 0));
  ASSERT_FALSE(above.empty());
  CcspOptions options;
  options.budget = 20;
  auto r = SolveCcsp(p->Problem(), options);
  ASSERT_TRUE(r.has_value()) << r.error().ToString();
  EXPECT_FALSE(r->feasible);
  EXPECT_EQ(r->samples_used, 20);
  ASSERT_FALSE(r->modes.empty());
  const std::string feedback = r->Feedback();
  std::istringstream lines(feedback);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    EXPECT_THAT(line, MatchesRegex("20 occurrences: Step 0, Action pick, Violation: \\[Twin\\] "
                                   "Collision detected between object_[0-9]+ object gripper "
                                   "finger"));
    const std::string name = line.substr(line.find("object_"));
    EXPECT_TRUE(above.contains(name.substr(0, name.find(' ')))) << line;
  }
  EXPECT_EQ(n, std::min<int>(2, int(r->modes.size())));
  EXPECT_GE(n, 1);
}

TEST(CcspIntegrationTest, PyramidNarrowOffsetSucceedsWhereTheWideOneIsUnstable) {
  const domains::Task* pyramid = domains::FindTask("pyramid");
  ASSERT_NE(pyramid, nullptr);
  ASSERT_TRUE(pyramid->twin_options.stability_check);
  CcspOptions options;
  options.budget = 40;
  auto wide = Make("pyramid", 1, "pyramid_wide_offset.py");
  auto rw = SolveCcsp(wide->Problem(), options);
  ASSERT_TRUE(rw.has_value()) << rw.error().ToString();
  EXPECT_FALSE(rw->feasible);
  EXPECT_THAT(rw->Feedback(), HasSubstr("Step 5, Action place, Violation: Unstable placement"));

  auto narrow = Make("pyramid", 1, "pyramid_narrow_offset.py");
  auto rn = SolveCcsp(narrow->Problem(), options);
  ASSERT_TRUE(rn.has_value()) << rn.error().ToString();
  ASSERT_TRUE(rn->feasible) << rn->Feedback();
  const domains::Outcome e = ExecutePlan(*narrow, rn->plan);
  EXPECT_TRUE(e.goal.met) << e.goal.reason;
}

TEST(CcspIntegrationTest, OneAndTwoThreadsGiveIdenticalResults) {
  for (bool stop : {true, false}) {
    auto p = Make("unstack", 0, "unstack_clear_then_place.py");
    CcspOptions options;
    options.budget = 24;
    options.stop_at_first_feasible = stop;
    options.episode_seed = 7;
    options.threads = 1;
    auto one = SolveCcsp(p->Problem(), options);
    ASSERT_TRUE(one.has_value()) << one.error().ToString();
    auto q = Make("unstack", 0, "unstack_clear_then_place.py");
    options.threads = 2;
    auto two = SolveCcsp(q->Problem(), options);
    ASSERT_TRUE(two.has_value()) << two.error().ToString();
    EXPECT_EQ(two->timing.threads, 2);
    EXPECT_EQ(WithoutTiming(*one), WithoutTiming(*two)) << "stop_at_first_feasible=" << stop;
  }
}

TEST(CcspIntegrationTest, ProgramErrorsForSomeValuesAreAModeAndSamplingGoesOn) {
  auto p = Make("unstack", 0, "unstack_raises_sometimes.py");
  CcspOptions options;
  options.budget = 30;
  options.stop_at_first_feasible = false;
  auto r = SolveCcsp(p->Problem(), options);
  ASSERT_TRUE(r.has_value()) << r.error().ToString();
  EXPECT_EQ(r->samples_used, 30);
  const CcspStatistics& s = r->statistics;
  EXPECT_GT(s.program_errors, 0);
  EXPECT_LT(s.program_errors, 30);
  bool found = false;
  for (const ViolationMode& m : r->modes) {
    if (m.Text() == "Program error: ValueError: x_offset is too far from the bowl centre") {
      found = true;
      EXPECT_EQ(m.count, s.program_errors);
    }
  }
  EXPECT_TRUE(found);
  // The samples that did not raise were simulated and some passed.
  EXPECT_TRUE(r->feasible);
  EXPECT_GT(s.feasible, 0);
}

TEST(CcspIntegrationTest, BadProgramIsALoadErrorNotACrash) {
  auto p =
      TaskProblem::ForTask("unstack", 0, "```python\ndef gen_plan(initial, x):\n  return [\n```\n",
                           {}, LoadedMachineOptions());
  ASSERT_FALSE(p.has_value());
  EXPECT_THAT(p.error().ToString(), HasSubstr("line"));
}

TEST(CcspIntegrationTest, UnknownTaskIsAnErrorListingTheValidOnes) {
  auto p = TaskProblem::ForTask("nosuch", 0, Fixture("unstack_pick_buried.py"));
  ASSERT_FALSE(p.has_value());
  EXPECT_THAT(p.error().ToString(), HasSubstr("nosuch"));
  EXPECT_THAT(p.error().ToString(), HasSubstr("unstack"));
}

TEST(CcspIntegrationTest, ABorrowedInstanceIsUsedAsIs) {
  auto instance = domains::MakeInstance("unstack", 0);
  ASSERT_TRUE(instance.has_value()) << instance.error().ToString();
  auto p =
      TaskProblem::Create(**instance, Fixture("unstack_pick_buried.py"), LoadedMachineOptions());
  ASSERT_TRUE(p.has_value()) << p.error().ToString();
  EXPECT_EQ(&(*p)->instance(), instance->get());
  EXPECT_EQ((*p)->DefaultBudget(), 1000);  // the paper's budget, not the protocol's 250
  CcspOptions options;
  options.budget = 5;
  auto r = SolveCcsp((*p)->Problem(), options);
  ASSERT_TRUE(r.has_value()) << r.error().ToString();
  EXPECT_FALSE(r->feasible);
  EXPECT_EQ(r->samples_used, 5);
}

}  // namespace
}  // namespace ifl::ccsp
