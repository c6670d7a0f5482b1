// The YCB primitive compounds: fitted to the protocol's measured extents and resting heights,
// documented masses, and at rest where the scene puts them.
#include "sim/ycb_objects.h"

#include <gtest/gtest.h>

#include <numbers>

#include "domains/ycb/ycb_geometry.h"
#include "domains/ycb/ycb_goal_checks.h"
#include "domains/ycb/ycb_scenes.h"
#include "sim/twin.h"

namespace ifl::ycb {
namespace {

using sim::ObjectKind;

TEST(YcbObjectsTest, CompoundsFitTheMeasuredBoundsAndRestingHeights) {
  ASSERT_EQ(sim::YcbKinds().size(), 6u);
  for (ObjectKind kind : sim::YcbKinds()) {
    const auto& info = sim::YcbInfo(kind);
    Vec3 lo, hi;
    sim::PiecesAabb(info.pieces, lo, hi);
    SCOPED_TRACE(std::string(info.category));
    // Within 4 mm of the mesh bounds on every side, and exactly on the resting plane.
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(lo[k], info.bounds_min[k], 4e-3) << "axis " << k;
      EXPECT_NEAR(hi[k], info.bounds_max[k], 4e-3) << "axis " << k;
    }
    EXPECT_NEAR(lo.z(), -info.com_height, 1e-4);
    EXPECT_GT(info.mass, 0.0);
    // The geometry module agrees with the table.
    EXPECT_NEAR(LowestPoint(kind, Pose::FromXyzRpy(0, -0.5, info.com_height, 0, 0, 0.7)), 0.0,
                1e-9);
  }
  // Protocol numbers (§3.2) and published masses (background §4.4).
  EXPECT_NEAR(sim::YcbInfo(ObjectKind::kBanana).extents.x(), 0.1089, 1e-4);
  EXPECT_NEAR(sim::YcbInfo(ObjectKind::kPottedMeatCan).com_height, 0.0410, 1e-4);
  EXPECT_NEAR(sim::YcbInfo(ObjectKind::kStrawberry).com_height, 0.0213, 1e-4);
  EXPECT_DOUBLE_EQ(sim::YcbInfo(ObjectKind::kPowerDrill).mass, 0.895);
  EXPECT_DOUBLE_EQ(sim::YcbInfo(ObjectKind::kStrawberry).mass, 0.018);
  EXPECT_EQ(sim::ObjectKindFromName("potted_meat_can"), ObjectKind::kPottedMeatCan);
  EXPECT_EQ(sim::ObjectKindName(ObjectKind::kPowerDrill), "power_drill");
  EXPECT_FALSE(sim::ObjectKindFromName("hammer"));
}

TEST(YcbObjectsTest, EveryObjectRestsWhereTheSceneSpawnsIt) {
  sim::Scene s;
  int i = 0;
  for (ObjectKind kind : sim::YcbKinds()) {
    // A row along x, yaws varied.
    s.objects.push_back(
        MakeYcbObject(i, {kind, "red"}, -0.25 + 0.1 * i, i % 2 ? -0.35 : -0.65, 0.4 * i));
    ++i;
  }
  sim::WorldState state;
  for (const auto& o : s.objects) state.objects.push_back({o.name, o.pose});
  auto settled = sim::SettleState(s, state, YcbTwinOptions(), 2.0);
  ASSERT_TRUE(settled) << settled.error().message;
  for (const auto& o : s.objects) {
    const auto* after = settled->state.Find(o.name);
    SCOPED_TRACE(o.name);
    EXPECT_LT((after->pose.position - o.pose.position).norm(), 1e-3);
    EXPECT_LT(AngleBetween(after->pose.orientation, o.pose.orientation), 0.01);
    EXPECT_TRUE(settled->Touching(o.name, "table"));
  }
}

}  // namespace
}  // namespace ifl::ycb
