// Arrange-YCB goal checks on constructed successes and near misses, and a hand-written
// feasible plan per task that passes in the twin and meets the goal.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "domains/task_registry.h"
#include "domains/ycb/grasp_sampler.h"
#include "domains/ycb/ycb_goal_checks.h"
#include "domains/ycb/ycb_scenes.h"
#include "sim/twin.h"
#include "sim/ycb_objects.h"

namespace ifl::ycb {
namespace {

using sim::ObjectKind;
using ::testing::HasSubstr;
constexpr double kYcbGoalPi = std::numbers::pi;

sim::WorldState YcbGoalStateOf(const sim::Scene& s) {
  sim::WorldState st;
  for (const auto& o : s.objects) st.objects.push_back({o.name, o.pose});
  return st;
}

// The packing scene's three objects as given (x, y of each centroid).
sim::Scene Packed(double s1x, double s1y, double s2x, double s2y) {
  sim::Scene s;
  s.objects.push_back(MakeYcbObject(0, {ObjectKind::kBanana, "yellow"}, 0.0, -0.5, 0.0));
  s.objects.push_back(MakeYcbObject(1, {ObjectKind::kStrawberry, "red"}, s1x, s1y, 0.0));
  s.objects.push_back(MakeYcbObject(2, {ObjectKind::kStrawberry, "red"}, s2x, s2y, 0.0));
  return s;
}

TEST(YcbGoalTest, PackingPassesInsideAndNamesTheObjectOutside) {
  const sim::Scene ok = Packed(-0.058, -0.46, -0.058, -0.54);
  auto r = CheckPackingYcb(ok, YcbGoalStateOf(ok));
  EXPECT_TRUE(r.met) << r.reason;
  EXPECT_THAT(r.reason, HasSubstr("object_2 dx -0.058"));
  // 5 mm too far out in x.
  const sim::Scene out = Packed(-0.065, -0.46, -0.058, -0.54);
  r = CheckPackingYcb(out, YcbGoalStateOf(out));
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr("object_1 (strawberry) is 0.00"));
  EXPECT_THAT(r.reason, HasSubstr("outside the 0.06 square in x"));
  // 3 cm out in y.
  const sim::Scene far = Packed(-0.058, -0.46, -0.058, -0.59);
  r = CheckPackingYcb(far, YcbGoalStateOf(far));
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr("object_2 (strawberry) is 0.030 m outside the 0.06 square in y"));
  // Inside the square on top of the banana: the goal text ("Place all of the items within 0.06
  // of the center of the table") allows stacking, so the check accepts it (issue 21).
  sim::Scene on_banana = Packed(-0.058, -0.46, -0.0157, -0.5 - 0.0119);
  on_banana.objects[2].pose.position.z() += 0.0367;
  r = CheckPackingYcb(on_banana, YcbGoalStateOf(on_banana));
  EXPECT_TRUE(r.met) << r.reason;
  EXPECT_THAT(r.reason, HasSubstr("object_2 dx -0.016 dy -0.012 on object_0"));
  // ...but not on the banana when the banana's centre is outside the square.
  sim::Scene stack_out = on_banana;
  for (int i : {0, 2}) stack_out.objects[std::size_t(i)].pose.position.x() += 0.08;
  r = CheckPackingYcb(stack_out, YcbGoalStateOf(stack_out));
  EXPECT_FALSE(r.met) << r.reason;
  EXPECT_THAT(r.reason, HasSubstr("object_0 (banana) is 0.020 m outside the 0.06 square in x"));
  // Still in the hand.
  sim::WorldState held = YcbGoalStateOf(ok);
  held.held = "object_1";
  EXPECT_FALSE(CheckPackingYcb(ok, held).met);
}

sim::Scene AppleAndCan(double apple_dx, double apple_z_above_can) {
  sim::Scene s;
  s.objects.push_back(MakeYcbObject(0, {ObjectKind::kPottedMeatCan, "blue"}, 0.1, -0.5, 0.0));
  s.objects.push_back(MakeYcbObject(1, {ObjectKind::kApple, "red"}, 0.1 + apple_dx, -0.5, 0.0));
  s.objects.push_back(MakeYcbObject(2, {ObjectKind::kPear, "green"}, -0.1, -0.5, 0.0));
  if (apple_z_above_can >= 0) {
    const auto& can = sim::YcbInfo(ObjectKind::kPottedMeatCan);
    s.objects[1].pose.position.z() += can.com_height + can.bounds_max.z() + apple_z_above_can;
  }
  return s;
}

TEST(YcbGoalTest, StackingNeedsSupportByAnotherObjectThatLasts) {
  const sim::Scene stacked = AppleAndCan(0.0, 0.0);
  auto r = CheckStackingYcb(stacked, YcbGoalStateOf(stacked));
  EXPECT_TRUE(r.met) << r.reason;
  EXPECT_THAT(r.reason, HasSubstr("object_1 (apple) rests on object_0 (potted_meat_can)"));
  // Side by side on the table: nothing is stacked.
  const sim::Scene apart = AppleAndCan(0.1, -1);
  r = CheckStackingYcb(apart, YcbGoalStateOf(apart));
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr("no object rests on another"));
  // Over the can's edge: the apple rolls off while settling.
  const sim::Scene edge = AppleAndCan(0.051 + 0.01, 0.0);
  r = CheckStackingYcb(edge, YcbGoalStateOf(edge));
  EXPECT_FALSE(r.met) << r.reason;
  EXPECT_THAT(r.reason, HasSubstr("no object rests on another"));
  // A stack the hand still holds does not count.
  sim::WorldState held = YcbGoalStateOf(stacked);
  held.held = "object_1";
  EXPECT_FALSE(CheckStackingYcb(stacked, held).met);
}

std::string YcbGoalMessages(const std::vector<Violation>& v) {
  std::string s;
  for (const auto& x : v) s += x.message + "; ";
  return s;
}

// Steps `plan` through a fresh twin of `scene`: every step feasible; returns the final state.
sim::WorldState RunFeasible(const domains::Task& task, const sim::Scene& scene, const Plan& plan) {
  auto model = sim::TwinModel::Build(scene, task.twin_options);
  EXPECT_TRUE(model);
  sim::Twin twin(*model);
  EXPECT_TRUE(task.validate_plan(plan, "plan"));
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const auto v = twin.Step(plan[i], static_cast<int>(i));
    EXPECT_TRUE(v.empty()) << "step " << i << " " << plan[i].ToString() << ": "
                           << YcbGoalMessages(v);
  }
  return twin.State();
}

Pose RestAt(ObjectKind kind, double x, double y, double yaw = 0.0) {
  return Pose::FromXyzRpy(x, y, sim::YcbInfo(kind).com_height, 0, 0, yaw);
}

TEST(YcbGoalTest, HandWrittenPackingPlanPassesInTheTwinAndMeetsTheGoal) {
  const domains::Task* task = domains::FindTask("ycb-packing");
  auto scene = task->SceneForSeed(1);
  ASSERT_TRUE(scene);
  // Banana: across its middle segment (closing along its x); strawberries by the centre.
  const Pose banana_grasp = MakeGrasp(-0.0151, -0.01145, 0.0);
  const Pose berry_grasp = MakeGrasp(0.0006, 0.0, kYcbGoalPi / 2);
  // The banana first (in this scene it lies near the centre), then the strawberries beside
  // its middle, clear of the banana's pads.
  const Plan plan = {
      Action{"pick", {std::string("object_0"), banana_grasp}},
      Action{"place",
             {std::string("object_0"), banana_grasp, RestAt(ObjectKind::kBanana, 0.0, -0.5)}},
      Action{"pick", {std::string("object_1"), berry_grasp}},
      Action{
          "place",
          {std::string("object_1"), berry_grasp, RestAt(ObjectKind::kStrawberry, -0.058, -0.445)}},
      Action{"pick", {std::string("object_2"), berry_grasp}},
      Action{
          "place",
          {std::string("object_2"), berry_grasp, RestAt(ObjectKind::kStrawberry, -0.058, -0.555)}},
  };
  const sim::WorldState final_state = RunFeasible(*task, *scene, plan);
  const auto r = task->check(*scene, final_state);
  EXPECT_TRUE(r.met) << r.reason;
  // The initial scene is not packed.
  EXPECT_FALSE(task->check(*scene, YcbGoalStateOf(*scene)).met);
}

TEST(YcbGoalTest, HandWrittenStackingPlanPassesInTheTwinAndMeetsTheGoal) {
  const domains::Task* task = domains::FindTask("ycb-stacking");
  auto scene = task->SceneForSeed(1);
  ASSERT_TRUE(scene);
  // The apple (object_2) onto the potted meat can (object_1), grasped by its centre.
  const sim::SceneObject* can = scene->Find("object_1");
  const auto& can_info = sim::YcbInfo(ObjectKind::kPottedMeatCan);
  Pose on_can = RestAt(ObjectKind::kApple, can->pose.position.x(), can->pose.position.y());
  on_can.position.z() += can_info.com_height + can_info.bounds_max.z();
  const Pose g = MakeGrasp(0.0, 0.0, 0.0);
  const Plan plan = {Action{"pick", {std::string("object_2"), g}},
                     Action{"place", {std::string("object_2"), g, on_can}}};
  const sim::WorldState final_state = RunFeasible(*task, *scene, plan);
  const auto r = task->check(*scene, final_state);
  EXPECT_TRUE(r.met) << r.reason;
  EXPECT_THAT(r.reason, HasSubstr("object_2 (apple) rests on object_1 (potted_meat_can)"));
  EXPECT_FALSE(task->check(*scene, YcbGoalStateOf(*scene)).met);
  // The same plan in execution mode (physics during the motions) also ends stacked.
  auto model = sim::TwinModel::Build(*scene, task->twin_options);
  Rng rng(1);
  const auto exec = sim::Execute(**model, plan, {}, rng);
  for (const auto& v : exec.step_violations) EXPECT_TRUE(v.empty()) << YcbGoalMessages(v);
  EXPECT_TRUE(task->check(*scene, exec.final_state).met);
}

}  // namespace
}  // namespace ifl::ycb
