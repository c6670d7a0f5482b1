#include "domains/drawing/drawing_twin.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ifl::drawing {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

TurtleState TwoObstacles() {
  TurtleState s;
  s.obstacles.push_back({"obstacle_0", 30.0, 30.0, 9.0, "red"});
  s.obstacles.push_back({"obstacle_1", 70.0, 70.0, 5.5, "teal"});
  return s;
}

Action Line(double x1, double y1, double x2, double y2) {
  return Action{"draw_line", {x1, y1, x2, y2}};
}

std::vector<std::string> Messages(const std::vector<Violation>& vs) {
  std::vector<std::string> out;
  for (const auto& v : vs) out.push_back(v.message);
  return out;
}

TEST(DrawingTwinTest, FreeLineHasNoViolationAndIsDrawn) {
  DrawingTwin twin(TwoObstacles());
  EXPECT_THAT(twin.Step(Line(0, 100, 100, 100), 0), IsEmpty());
  ASSERT_EQ(twin.state().drawn_lines.size(), 1u);
  EXPECT_EQ(twin.state().drawn_lines[0], (DrawnLine{0, 100, 100, 100}));
}

TEST(DrawingTwinTest, CollisionBoundaryIsRadiusPlusOneExactly) {
  DrawingTwin twin(TwoObstacles());
  // obstacle_0: centre (30, 30), r 9 -> clearance 10. A horizontal line at y = 40 touches.
  auto touching = twin.Step(Line(0, 40, 60, 40), 0);
  ASSERT_THAT(Messages(touching), ElementsAre("obstacle_0"));
  EXPECT_EQ(touching[0].kind, ViolationKind::kCollision);
  EXPECT_EQ(touching[0].entities, std::vector<std::string>{"obstacle_0"});
  EXPECT_DOUBLE_EQ(touching[0].values.at("clearance"), 10.0);
  EXPECT_DOUBLE_EQ(touching[0].values.at("distance"), 10.0);
  // just outside: the smallest double above 40
  const double above = std::nextafter(40.0, 100.0);
  EXPECT_THAT(twin.Step(Line(0, above, 60, above), 1), IsEmpty());
  // just inside
  const double below = std::nextafter(40.0, 0.0);
  EXPECT_THAT(Messages(twin.Step(Line(0, below, 60, below), 2)), ElementsAre("obstacle_0"));
}

TEST(DrawingTwinTest, CollisionBoundaryAtAnEndpointAndDiagonally) {
  DrawingTwin twin(TwoObstacles());
  // a line ending 6.5 = 5.5 + 1 to the left of obstacle_1's centre, pointing away
  EXPECT_THAT(Messages(twin.Step(Line(20, 70, 63.5, 70), 0)), ElementsAre("obstacle_1"));
  EXPECT_THAT(twin.Step(Line(20, 70, 63.5 - 1e-12, 70), 1), IsEmpty());
  // diagonal x + y = c: distance from (70, 70) is |140 - c| / sqrt(2); tangent at c = 140 -
  // 6.5 sqrt(2). One part in 1e9 either side is decided correctly.
  const double c = 140.0 - 6.5 * std::sqrt(2.0);
  EXPECT_THAT(Messages(twin.Step(Line(c - 40 + 1e-9, 40, c - 90 + 1e-9, 90), 2)),
              ElementsAre("obstacle_1"));
  EXPECT_THAT(twin.Step(Line(c - 40 - 1e-9, 40, c - 90 - 1e-9, 90), 3), IsEmpty());
}

TEST(DrawingTwinTest, LineThroughSeveralObstaclesNamesEachInOrder) {
  DrawingTwin twin(TwoObstacles());
  EXPECT_THAT(Messages(twin.Step(Line(0, 0, 100, 100), 0)),
              ElementsAre("obstacle_0", "obstacle_1"));
}

TEST(DrawingTwinTest, BoundsMessagesAreCorrectlyWordedAndOnlyForTheNewLine) {
  DrawingTwin twin(TwoObstacles());
  auto first = twin.Step(Line(-1, 50, 101, 105), 0);
  EXPECT_THAT(Messages(first), ElementsAre("x coordinate below environment minimum of 0",
                                           "x coordinate above environment maximum of 100",
                                           "y coordinate above environment maximum of 100"));
  for (const auto& v : first) EXPECT_EQ(v.kind, ViolationKind::kOutOfBounds);
  EXPECT_DOUBLE_EQ(first[0].values.at("x"), -1.0);
  EXPECT_DOUBLE_EQ(first[0].values.at("endpoint"), 1.0);
  EXPECT_DOUBLE_EQ(first[2].values.at("y"), 105.0);
  EXPECT_DOUBLE_EQ(first[2].values.at("endpoint"), 2.0);
  // the earlier out-of-bounds line is not reported again
  EXPECT_THAT(Messages(twin.Step(Line(0, 0, 0, -0.5), 1)),
              ElementsAre("y coordinate below environment minimum of 0"));
  EXPECT_THAT(twin.Step(Line(0, 0, 100, 0), 2), IsEmpty());  // the canvas edge is inside
}

TEST(DrawingTwinTest, RemoveObstacleAndOtherActionsAreRejected) {
  DrawingTwin twin(TwoObstacles());
  auto removed = twin.Step(Action{"remove_obstacle", {std::string("obstacle_0")}}, 0);
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(removed[0].kind, ViolationKind::kUnknownAction);
  EXPECT_THAT(removed[0].message, HasSubstr("remove_obstacle is not available"));
  EXPECT_EQ(twin.state().obstacles.size(), 2u);  // nothing removed
  // the obstacle still blocks
  EXPECT_THAT(Messages(twin.Step(Line(0, 30, 60, 30), 1)), ElementsAre("obstacle_0"));
  auto other = twin.Step(Action{"pick", {1.0, 2.0, 3.0}}, 2);
  ASSERT_EQ(other.size(), 1u);
  EXPECT_EQ(other[0].kind, ViolationKind::kUnknownAction);
  EXPECT_THAT(other[0].message, HasSubstr("unknown action 'pick'"));
}

TEST(DrawingTwinTest, BadArgumentsDrawNothing) {
  DrawingTwin twin(TwoObstacles());
  auto three = twin.Step(Action{"draw_line", {1.0, 2.0, 3.0}}, 0);
  ASSERT_EQ(three.size(), 1u);
  EXPECT_EQ(three[0].kind, ViolationKind::kBadArguments);
  EXPECT_EQ(three[0].message, "draw_line expects 4 parameters [x1, y1, x2, y2], got 3");
  auto text = twin.Step(Action{"draw_line", {1.0, std::string("a"), 3.0, 4.0}}, 1);
  ASSERT_EQ(text.size(), 1u);
  EXPECT_EQ(text[0].message, "draw_line parameter 2 must be a finite number");
  // NaN would slip through every comparison; it is rejected
  auto nan = twin.Step(Line(1, 2, std::numeric_limits<double>::quiet_NaN(), 4), 2);
  ASSERT_EQ(nan.size(), 1u);
  EXPECT_EQ(nan[0].message, "draw_line parameter 3 must be a finite number");
  EXPECT_THAT(twin.state().drawn_lines, IsEmpty());
}

TEST(DrawingTwinTest, ViolatingLinesAreStillDrawnAndResetRestoresTheObservedState) {
  TurtleState observed = TwoObstacles();
  observed.drawn_lines.push_back({1, 1, 2, 2});
  DrawingTwin twin(observed);
  twin.Step(Line(0, 30, 60, 30), 0);
  twin.Step(Line(-5, 0, 0, 0), 1);
  EXPECT_EQ(twin.state().drawn_lines.size(), 3u);
  twin.Reset();
  EXPECT_EQ(twin.state(), observed);
}

}  // namespace
}  // namespace ifl::drawing
