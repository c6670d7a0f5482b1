#include "domains/drawing/embodied_drawing_twin.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace ifl::drawing {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;

TurtleState OneObstacle() {
  TurtleState s;
  s.obstacles.push_back({"obstacle_0", 50.0, 50.0, 5.0, "green"});
  return s;
}

Action EmbodiedDrawingTwinLine(double x1, double y1, double x2, double y2) {
  return Action{"draw_line", {x1, y1, x2, y2}};
}

TEST(CanvasTest, MapsTheCanvasOntoTheTable) {
  const Vec3 origin = CanvasToTable({0, 0});
  EXPECT_DOUBLE_EQ(origin.x(), -0.3);
  EXPECT_DOUBLE_EQ(origin.y(), -0.8);
  EXPECT_DOUBLE_EQ(origin.z(), 0.06);
  const Vec3 far = CanvasToTable({100, 100});
  EXPECT_NEAR(far.x(), 0.3, 1e-12);
  EXPECT_NEAR(far.y(), -0.2, 1e-12);
  const Vec3 mid = CanvasToTable({50, 50});
  EXPECT_NEAR(mid.x(), 0.0, 1e-12);
  EXPECT_NEAR(mid.y(), -0.5, 1e-12);
  const Point back = TableToCanvas(CanvasToTable({12.5, 87.25}));
  EXPECT_NEAR(back.x, 12.5, 1e-9);
  EXPECT_NEAR(back.y, 87.25, 1e-9);
  // the pen points down: the tool z axis is world -z
  const Vec3 z = PenPose({10, 20}).Rotation().col(2);
  EXPECT_NEAR(z.z(), -1.0, 1e-12);
}

TEST(EmbodiedDrawingTwinTest, TheWholeCanvasIsReachableAtDrawingHeight) {
  EmbodiedDrawingTwin twin(OneObstacle());
  // the four edges of the canvas, far edge included
  EXPECT_THAT(twin.Step(EmbodiedDrawingTwinLine(0, 0, 100, 0), 0), IsEmpty());
  EXPECT_THAT(twin.Step(EmbodiedDrawingTwinLine(100, 0, 100, 100), 1), IsEmpty());
  EXPECT_THAT(twin.Step(EmbodiedDrawingTwinLine(100, 100, 0, 100), 2), IsEmpty());
  EXPECT_THAT(twin.Step(EmbodiedDrawingTwinLine(0, 100, 0, 0), 3), IsEmpty());
  // and the tip really is where the last endpoint maps to
  const Pose tip = sim::ForwardKinematics(twin.joints());
  const Vec3 hover = CanvasToTable({0, 0}, kPenTipZ + kPenHoverHeight);
  EXPECT_NEAR((tip.position - hover).norm(), 0.0, 1e-9);
}

TEST(EmbodiedDrawingTwinTest, UnreachableEndpointsAreIkFailures) {
  // drawing 0.3 m above the table puts the far corners (canvas y = 0) out of reach
  // (docs/kinematics.md: far corners reachable up to z ~ 0.244)
  EmbodiedDrawingTwin twin(OneObstacle(), {.tip_z = 0.3, .hover_height = 0.1});
  auto v = twin.Step(EmbodiedDrawingTwinLine(0, 0, 0, 100), 0);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v[0].kind, ViolationKind::kIkFailure);
  EXPECT_THAT(v[0].message, HasSubstr("IK Failure: hover above the line start (0.0, 0.0)"));
  bool start = false, end = false;
  for (const auto& x : v) {
    EXPECT_EQ(x.kind, ViolationKind::kIkFailure);
    if (x.message.find("line start (0.0, 0.0) at table (-0.300, -0.800, 0.300)") !=
        std::string::npos) {
      start = true;
    }
    if (x.message.find("line end") != std::string::npos) end = true;
  }
  EXPECT_TRUE(start);
  EXPECT_FALSE(end);  // (0, 100) maps to the near corner, reachable at this height
  // a line on the near side is fine
  EXPECT_THAT(twin.Step(EmbodiedDrawingTwinLine(20, 90, 80, 90), 1), IsEmpty());
}

TEST(EmbodiedDrawingTwinTest, KeepsThePlanarChecks) {
  EmbodiedDrawingTwin twin(OneObstacle());
  auto v = twin.Step(EmbodiedDrawingTwinLine(0, 50, 100, 50), 0);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].message, "obstacle_0");
  // off the canvas: only the planar bounds check, no IK (the robot does not move)
  v = twin.Step(EmbodiedDrawingTwinLine(-10, 0, 10, 0), 1);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].message, "x coordinate below environment minimum of 0");
  v = twin.Step(Action{"remove_obstacle", {std::string("obstacle_0")}}, 2);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::kUnknownAction);
  twin.Reset();
  EXPECT_TRUE(twin.state().drawn_lines.empty());
  EXPECT_EQ(twin.joints(), sim::kHomeJoints);
}

}  // namespace
}  // namespace ifl::drawing
