// Reachable's robot (ccsp/ur5e_reach.h) agrees with the twin: a pick at a point passes its IK
// exactly when Ur5eReach says the point is reachable, over the table and up out of reach.
#include "ccsp/ur5e_reach.h"

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "sim/scene.h"
#include "sim/twin.h"

namespace ifl::ccsp {
namespace {

// Whether the twin's pick at p passes its IK: nullopt when another check (the protocol's
// workspace bounds) refuses the pick before the arm moves.
std::optional<bool> TwinPickHasIk(sim::Twin& twin, const Vec3& p) {
  twin.Reset();
  const std::vector<Violation> violations = twin.Step(Action{"pick", {p.x(), p.y(), p.z()}}, 0);
  for (const Violation& v : violations) {
    if (v.kind == ViolationKind::kIkFailure) return false;
  }
  if (!violations.empty()) return std::nullopt;
  return true;
}

TEST(Ur5eReach, AgreesWithTheTwinsPickOverTheTableAndAboveIt) {
  sim::Scene empty;  // the table and the robot only
  auto model = sim::TwinModel::Build(empty, {});
  ASSERT_TRUE(model) << model.error().ToString();
  sim::Twin twin(*model);
  const Ur5eReach reach;
  int reachable = 0, unreachable = 0;
  // Over the table (the protocol's bounds refuse a pick beyond them before the arm moves) and
  // up to 0.9 m above it, where the far corners leave the arm's reach.
  for (double x : {sim::kTableXMin, 0.0, sim::kTableXMax}) {
    for (double y : {sim::kTableYMin, -0.5, sim::kTableYMax}) {
      for (double z = 0.0; z <= 0.9; z += 0.1) {
        const Vec3 p(x, y, z);
        std::string detail;
        const bool says = reach.Reachable(p, detail);
        const std::optional<bool> twin_says = TwinPickHasIk(twin, p);
        ASSERT_TRUE(twin_says.has_value()) << "a pick inside the bounds";
        EXPECT_EQ(says, *twin_says)
            << fmt::format("at ({:.3f}, {:.3f}, {:.3f}): {}", p.x(), p.y(), p.z(), detail);
        (says ? reachable : unreachable) += 1;
      }
    }
  }
  // The grid crosses the workspace's boundary: both answers occur.
  EXPECT_GT(reachable, 5);
  EXPECT_GT(unreachable, 5);
  std::string detail;
  EXPECT_FALSE(reach.Reachable(Vec3(0, -2.0, 0.02), detail));
  EXPECT_NE(detail.find("no IK solution"), std::string::npos) << detail;
  EXPECT_FALSE(reach.Reachable(Vec3(std::nan(""), 0, 0), detail));
}

}  // namespace
}  // namespace ifl::ccsp
