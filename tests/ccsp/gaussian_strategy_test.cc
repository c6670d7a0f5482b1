#include "ccsp/gaussian_strategy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ccsp/ccsp_solver.h"
#include "fake_world.h"

namespace ifl::ccsp {
namespace {

namespace fake = ::ifl::ccsp::testing;
using GaussianStrategyCounter = std::shared_ptr<std::atomic<std::int64_t>>;

CcspProblem GaussianProblem(fake::FakeTable table, Plan base, GaussianStrategyCounter resets) {
  CcspProblem p;
  p.make_simulator = [t = std::move(table), resets] {
    return std::make_unique<fake::FakeTableSimulator>(t, resets);
  };
  p.base_plan = std::move(base);
  return p;
}

fake::FakeTable BlockedPlacement() {
  fake::FakeTable t;
  t.blocks = {{"object_2", 0.0, -0.5, 0.05}};
  t.obstacles = {{"object_5", 0.15, -0.4, 0.05}};
  return t;
}

TEST(GaussianStrategyTest, FindsAPerturbedFeasiblePlan) {
  const Plan base = fake::PickPlace(0.0, -0.5, 0.15, -0.4);  // places onto object_5
  CcspOptions o;
  o.strategy = StrategyKind::kGaussian;
  o.budget = 200;
  o.episode_seed = 8;
  Result<CcspResult> r1 = SolveCcsp(GaussianProblem(BlockedPlacement(), base, nullptr), o);
  ASSERT_TRUE(r1) << r1.error().ToString();
  ASSERT_TRUE(r1->feasible);
  EXPECT_EQ(r1->strategy, "gaussian");
  EXPECT_NE(r1->plan, base);
  const double x = std::get<double>(r1->plan[1].params[0]);
  const double y = std::get<double>(r1->plan[1].params[1]);
  EXPECT_GE(std::hypot(x - 0.15, y + 0.4), 0.05);
  EXPECT_GT(r1->modes.size(), 0u);  // the failed attempts before it
  // the same answer on two threads
  o.threads = 2;
  Result<CcspResult> r2 = SolveCcsp(GaussianProblem(BlockedPlacement(), base, nullptr), o);
  ASSERT_TRUE(r2);
  Json a = ToJson(*r1), b = ToJson(*r2);
  a.erase("timing");
  b.erase("timing");
  EXPECT_EQ(a, b);
  // parameters are named after the plan positions
  ASSERT_EQ(r1->parameters.size(), 4u);
  EXPECT_EQ(r1->parameters[2].name, "step1.place[0]");
}

TEST(GaussianStrategyTest, RespectsItsBudget) {
  fake::FakeTable t = BlockedPlacement();
  t.bounds = {-100.0, 100.0, -100.0, 100.0};
  t.obstacles = {{"object_5", 0.0, -0.5, 1000.0}};  // covers the whole table
  auto resets = std::make_shared<std::atomic<std::int64_t>>(0);
  CcspOptions o;
  o.strategy = StrategyKind::kGaussian;
  o.budget = 77;
  o.threads = 2;
  Result<CcspResult> r =
      SolveCcsp(GaussianProblem(t, fake::PickPlace(0, -0.5, 0.1, -0.4), resets), o);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->feasible);
  EXPECT_EQ(r->samples_used, 77);
  EXPECT_EQ(resets->load(), 77);
  EXPECT_EQ(r->Feedback(),
            "77 occurrences: Step 0, Action pick, Violation: [Twin] Collision "
            "detected between object_5 object gripper finger\n");
}

TEST(GaussianStrategyTest, NoiseIsRelativeAndRamps) {
  GaussianOptions g;
  g.max_relative_noise = 0.5;
  g.length_scale = kDrawingLengthScale;
  const GaussianStrategy s(fake::PickPlace(1, 2, 3, 4), g, 100);
  EXPECT_DOUBLE_EQ(s.LengthSigma(99), 50.0);
  EXPECT_DOUBLE_EQ(s.LengthSigma(0), 0.5);  // never a plain replay
  EXPECT_DOUBLE_EQ(s.AngleSigma(99), 0.5 * std::numbers::pi);
  EXPECT_LT(s.LengthSigma(10), s.LengthSigma(11));
}

TEST(GaussianStrategyTest, UnperturbedReplayIsAnExplicitOption) {
  GaussianOptions g;
  g.include_unperturbed = true;
  const Plan base = fake::PickPlace(0.0, -0.5, 0.1, -0.4);
  const GaussianStrategy s(base, g, 50);
  EXPECT_EQ(s.LengthSigma(0), 0.0);
  EXPECT_DOUBLE_EQ(s.LengthSigma(49), g.max_relative_noise * g.length_scale);
  const std::vector<Proposal> p = s.Propose(0, 2, {1, 0}, nullptr, nullptr);
  ASSERT_EQ(p.size(), 2u);
  ASSERT_TRUE(p[0].plan);
  EXPECT_EQ(*p[0].plan, base);
  EXPECT_NE(*p[1].plan, base);
}

TEST(GaussianStrategyTest, PerturbsNumbersAndPosesButNotNames) {
  const Pose grasp = Pose::FromXyzRpy(0.01, 0.0, 0.005, 0.0, std::numbers::pi, 0.3);
  const Plan base{Action{"place", {std::string("object_2"), grasp, 0.25}}};
  const GaussianStrategy s(base, {}, 10);
  ASSERT_EQ(s.parameters().size(), 3u);
  EXPECT_EQ(s.parameters()[0].shape, ValueShape::kCategory);
  EXPECT_EQ(s.parameters()[1].shape, ValueShape::kPose);
  const std::vector<Proposal> p = s.Propose(3, 1, {4, 2}, nullptr, nullptr);
  const Action& a = (*p[0].plan)[0];
  EXPECT_EQ(std::get<std::string>(a.params[0]), "object_2");
  const Pose& g = std::get<Pose>(a.params[1]);
  EXPECT_NE(g.position, grasp.position);
  EXPECT_FALSE(g.orientation.isApprox(grasp.orientation));
  // still top-down: the approach axis is unchanged by a yaw perturbation
  EXPECT_NEAR((g.orientation * Vec3::UnitZ()).z(), -1.0, 1e-9);
  EXPECT_NE(std::get<double>(a.params[2]), 0.25);
  // a pure function of the sample index, independent of the batch
  const std::vector<Proposal> batch = s.Propose(0, 5, {4, 2}, nullptr, nullptr);
  EXPECT_EQ(*batch[3].plan, *p[0].plan);
}

}  // namespace
}  // namespace ifl::ccsp
