// Each goal check passes a constructed correct drawing (in several stroke orders and
// directions) and fails near misses with the matching reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "domains/drawing/arrow_check.h"
#include "domains/drawing/drawing_task.h"
#include "domains/drawing/enclosed_check.h"
#include "domains/drawing/letter_check.h"
#include "domains/drawing/star_check.h"

namespace ifl::drawing {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

Point Polar(Point c, double r, double degrees) {
  return {c.x + r * std::cos(degrees * kDeg), c.y + r * std::sin(degrees * kDeg)};
}

std::vector<Segment> Reversed(std::vector<Segment> s) {
  for (Segment& x : s) std::swap(x.a, x.b);
  std::reverse(s.begin(), s.end());
  return s;
}

std::vector<Segment> Shuffled(std::vector<Segment> s) {
  // a fixed permutation, with every other stroke flipped
  std::rotate(s.begin(), s.begin() + 2, s.end());
  for (std::size_t i = 0; i < s.size(); i += 2) std::swap(s[i].a, s[i].b);
  return s;
}

// polyline through the points
std::vector<Segment> Path(const std::vector<Point>& p, bool closed = false) {
  std::vector<Segment> out;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) out.push_back({p[i], p[i + 1]});
  if (closed) out.push_back({p.back(), p.front()});
  return out;
}

// ---- star ----

std::vector<Point> StarPoints(const std::vector<double>& angles, double r = 30.0,
                              Point c = {50, 50}) {
  std::vector<Point> p;
  for (double a : angles) p.push_back(Polar(c, r, a));
  return p;
}

const std::vector<double> kRegular = {90, 162, 234, 306, 18};

std::vector<Segment> Pentagram(const std::vector<Point>& p) {
  return Path({p[0], p[2], p[4], p[1], p[3]}, /*closed=*/true);
}

TEST(StarCheckTest, PassesARegularPentagramInAnyOrderAndDirection) {
  const auto star = Pentagram(StarPoints(kRegular));
  for (const auto& lines : {star, Reversed(star), Shuffled(star)}) {
    const GoalCheck r = CheckStar(lines);
    EXPECT_TRUE(r.passed) << r.reason;
    EXPECT_THAT(r.reason, HasSubstr("radius 30.0"));
  }
}

TEST(StarCheckTest, PassesAStrokeDrawnInPiecesAndSmallJoinErrors) {
  auto star = Pentagram(StarPoints(kRegular));
  const Segment s = star[1];
  const Point cut = s.a + 0.4 * (s.b - s.a);
  const Point cut2 = s.a + 0.7 * (s.b - s.a);
  star[1] = {s.a, cut};
  star.push_back({cut2, cut});
  star.push_back({cut2, s.b});
  star[3].a = star[3].a + Point{0.4, -0.3};  // within the 1-unit join tolerance
  const GoalCheck r = CheckStar(star);
  EXPECT_TRUE(r.passed) << r.reason;
}

TEST(StarCheckTest, FailsAPentagon) {
  const GoalCheck r = CheckStar(Path(StarPoints(kRegular), /*closed=*/true));
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("crosses 0 other stroke(s)"));
}

TEST(StarCheckTest, FailsAnOpenStar) {
  auto star = Pentagram(StarPoints(kRegular));
  star[4].b = star[4].b + Point{3.0, 0.0};  // the last stroke misses the first point
  const GoalCheck r = CheckStar(star);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("not closed"));
  star.pop_back();
  EXPECT_THAT(CheckStar(star).reason, HasSubstr("the drawing has 4"));
}

TEST(StarCheckTest, FailsPointsOffTheCircle) {
  auto p = StarPoints(kRegular);
  p[0] = Polar({50, 50}, 18.0, 90);
  const GoalCheck r = CheckStar(Pentagram(p));
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("not on one circle"));
}

TEST(StarCheckTest, FailsUnevenSpacing) {
  const GoalCheck r = CheckStar(Pentagram(StarPoints({90, 190, 234, 306, 18})));
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("unevenly spaced"));
  // a mild irregularity passes
  EXPECT_TRUE(CheckStar(Pentagram(StarPoints({90, 170, 234, 300, 18}))).passed);
}

TEST(StarCheckTest, FailsExtraStrokes) {
  auto star = Pentagram(StarPoints(kRegular));
  star.push_back({{5, 5}, {10, 5}});
  const GoalCheck r = CheckStar(star);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("the drawing has 6"));
}

// ---- arrow ----

std::vector<Obstacle> ArrowScene() {
  return {{"obstacle_0", 20.0, 85.0, 6.0, "blue"},
          {"obstacle_1", 85.0, 50.0, 12.0, "red"},
          {"obstacle_2", 50.0, 15.0, 8.0, "green"}};
}

// tail -> tip, head strokes from the tip at +-half_angle off backwards
std::vector<Segment> Arrow(Point tail, Point tip, double barb = 7.0, double half_angle = 30.0) {
  const Point back = Normalized(tail - tip);
  const double a = std::atan2(back.y, back.x) / kDeg;
  return {{tail, tip},
          {tip, Polar(tip, barb, a + half_angle)},
          {tip, Polar(tip, barb, a - half_angle)}};
}

TEST(ArrowCheckTest, PassesAnArrowAtTheLargestObstacle) {
  const auto arrow = Arrow({20, 50}, {60, 50});
  for (const auto& lines : {arrow, Reversed(arrow), Shuffled(arrow)}) {
    const GoalCheck r = CheckArrow(lines, ArrowScene());
    EXPECT_TRUE(r.passed) << r.reason;
    EXPECT_THAT(r.reason, HasSubstr("points at obstacle_1"));
  }
}

TEST(ArrowCheckTest, PassesAClosedTriangularHead) {
  // shaft ends at the base of the triangle; the base is an allowed extra stroke
  const Point tip{60, 50};
  const Point h1 = Polar(tip, 7.0, 150), h2 = Polar(tip, 7.0, 210);
  const std::vector<Segment> lines = {{{20, 50}, {h1.x, 50}}, {h1, tip}, {h2, tip}, {h1, h2}};
  const GoalCheck r = CheckArrow(lines, ArrowScene());
  EXPECT_TRUE(r.passed) << r.reason;
}

TEST(ArrowCheckTest, PointingErrorLimitIs15Degrees) {
  const Point tip{60, 50};
  // the direction from the tip to obstacle_1's centre is +x
  const GoalCheck ok = CheckArrow(Arrow(Polar(tip, 40, 180 + 14), tip), ArrowScene());
  EXPECT_TRUE(ok.passed) << ok.reason;
  const GoalCheck off = CheckArrow(Arrow(Polar(tip, 40, 180 + 16), tip), ArrowScene());
  EXPECT_FALSE(off.passed);
  EXPECT_THAT(off.reason, HasSubstr("16.0° away from obstacle_1 (the largest"));
}

TEST(ArrowCheckTest, FailsAnArrowAtASmallerObstacle) {
  const GoalCheck r = CheckArrow(Arrow({50, 50}, {50, 30}), ArrowScene());  // at obstacle_2
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("away from obstacle_1"));
}

TEST(ArrowCheckTest, FailsMalformedHeads) {
  const Point tip{60, 50};
  // both head strokes on the same side
  std::vector<Segment> one_sided = {
      {{20, 50}, tip}, {tip, Polar(tip, 7, 150)}, {tip, Polar(tip, 7, 170)}};
  // (ambiguous: read with the middle stroke as the shaft, the shaft is too short)
  GoalCheck r = CheckArrow(one_sided, ArrowScene());
  EXPECT_FALSE(r.passed);
  EXPECT_FALSE(r.reason.empty());
  // a head opening forwards (a Y, not an arrow)
  r = CheckArrow(Arrow({20, 50}, tip, 7.0, 140.0), ArrowScene());
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("leave the tip backwards"));
  // a missing head stroke
  auto arrow = Arrow({20, 50}, tip);
  arrow.pop_back();
  r = CheckArrow(arrow, ArrowScene());
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("the drawing has 2"));
  // head strokes longer than the shaft
  r = CheckArrow(Arrow({50, 50}, tip, 15.0), ArrowScene());
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("shorter than the head strokes"));
}

TEST(ArrowCheckTest, FailsExtraStrokes) {
  auto arrow = Arrow({20, 50}, {60, 50});
  arrow.push_back({{5, 5}, {5, 20}});
  const GoalCheck r = CheckArrow(arrow, ArrowScene());
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("1 stroke(s) are neither"));
}

// ---- letter M ----

const std::vector<Point> kM = {{20, 20}, {20, 60}, {40, 35}, {60, 60}, {60, 20}};

TEST(LetterCheckTest, PassesAnMInAnyOrderAndDirection) {
  const auto m = Path(kM);
  for (const auto& lines : {m, Reversed(m), Shuffled(m)}) {
    const GoalCheck r = CheckLetterM(lines);
    EXPECT_TRUE(r.passed) << r.reason;
  }
  // a vertical drawn in two pieces, and slightly slanted outer strokes
  auto pieces = m;
  pieces[0] = {{20, 20}, {20, 40}};
  pieces.push_back({{20, 40}, {20, 60}});
  EXPECT_TRUE(CheckLetterM(pieces).passed);
  EXPECT_TRUE(CheckLetterM(Path({{18, 20}, {22, 60}, {40, 30}, {58, 60}, {62, 20}})).passed);
}

TEST(LetterCheckTest, FailsAW) {
  const GoalCheck r = CheckLetterM(Path({{20, 60}, {20, 20}, {40, 45}, {60, 20}, {60, 60}}));
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("from an upward vertical"));
}

TEST(LetterCheckTest, FailsSlantedSides) {
  // the left side leans 25 degrees
  const GoalCheck r = CheckLetterM(Path({{11.35, 20}, {30, 60}, {45, 35}, {60, 60}, {60, 20}}));
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("left stroke"));
}

TEST(LetterCheckTest, FailsAVOutsideTheVerticals) {
  const GoalCheck r = CheckLetterM(Path({{20, 20}, {20, 60}, {70, 35}, {60, 60}, {60, 20}}));
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("not between the two verticals"));
}

TEST(LetterCheckTest, FailsAShallowV) {
  const GoalCheck r = CheckLetterM(Path({{20, 20}, {20, 60}, {40, 55}, {60, 60}, {60, 20}}));
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("too shallow"));
}

TEST(LetterCheckTest, FailsDisconnectedOrMissingStrokes) {
  auto m = Path(kM);
  m[2].a = m[2].a + Point{2.0, 2.0};  // gap at the V's bottom
  GoalCheck r = CheckLetterM(m);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("one connected path"));
  auto n = Path(kM);
  n.pop_back();
  r = CheckLetterM(n);
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("the drawing has 3"));
}

// ---- enclosing rectangle ----

std::vector<Obstacle> GoalCheckTwoObstacles() {
  return {{"obstacle_0", 30.0, 30.0, 8.0, "pink"}, {"obstacle_1", 70.0, 70.0, 10.0, "teal"}};
}

std::vector<Segment> Box(double x0, double y0, double x1, double y1) {
  return Path({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, /*closed=*/true);
}

TEST(EnclosedCheckTest, PassesARectangleAroundAnObstacle) {
  const auto box = Box(15, 15, 45, 45);
  for (const auto& lines : {box, Reversed(box), Shuffled(box)}) {
    const GoalCheck r = CheckEnclosed(lines, GoalCheckTwoObstacles());
    EXPECT_TRUE(r.passed) << r.reason;
    EXPECT_THAT(r.reason, HasSubstr("encloses obstacle_0"));
  }
}

TEST(EnclosedCheckTest, PassesARotatedRectangleAndSidesInPieces) {
  const Point c{30, 30};
  std::vector<Point> corners;
  for (double a : {30.0 + 40, 30.0 + 140, 30.0 + 220, 30.0 + 320})
    corners.push_back(Polar(c, 15, a));
  // corners at +-40 degrees around the rotated axis make a 2*15 sin40 by 2*15 cos40 rectangle
  const GoalCheck r = CheckEnclosed(Path(corners, true), GoalCheckTwoObstacles());
  EXPECT_TRUE(r.passed) << r.reason;
  auto box = Box(15, 15, 45, 45);
  box[0] = {{15, 15}, {30, 15}};
  box.push_back({{30, 15}, {45, 15}});
  EXPECT_TRUE(CheckEnclosed(box, GoalCheckTwoObstacles()).passed);
}

TEST(EnclosedCheckTest, TouchingTheCircleCountsAsCutting) {
  // the right side x = 38 is exactly at radius 8 from obstacle_0's centre
  GoalCheck r = CheckEnclosed(Box(15, 15, 38, 45), GoalCheckTwoObstacles());
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("cuts obstacle_0"));
  r = CheckEnclosed(Box(15, 15, std::nextafter(38.0, 100.0), 45), GoalCheckTwoObstacles());
  EXPECT_TRUE(r.passed) << r.reason;
}

TEST(EnclosedCheckTest, FailsARectangleCuttingAnother) {
  // encloses obstacle_0 but its corner region crosses obstacle_1
  const GoalCheck r = CheckEnclosed(Box(15, 15, 65, 65), GoalCheckTwoObstacles());
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("cuts obstacle_1"));
}

TEST(EnclosedCheckTest, FailsEmptyOpenAndSkewedShapes) {
  GoalCheck r = CheckEnclosed(Box(50, 10, 60, 20), GoalCheckTwoObstacles());
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("encloses no obstacle"));
  auto open = Box(15, 15, 45, 45);
  open[3].b = {15, 18};  // the last side stops 3 short of the first corner
  r = CheckEnclosed(open, GoalCheckTwoObstacles());
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("do not close"));
  // a parallelogram with 80 and 100 degree corners
  const double shift = 30.0 * std::tan(10.0 * kDeg);
  r = CheckEnclosed(Path({{15, 15}, {45, 15}, {45 + shift, 45}, {15 + shift, 45}}, true),
                    GoalCheckTwoObstacles());
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("not a right angle"));
  EXPECT_FALSE(CheckEnclosed({}, GoalCheckTwoObstacles()).passed);
}

TEST(EnclosedCheckTest, SeveralRectanglesPassAStrayStrokeFails) {
  auto lines = Box(15, 15, 45, 45);
  const auto second = Box(55, 55, 85, 85);
  lines.insert(lines.end(), second.begin(), second.end());
  GoalCheck r = CheckEnclosed(lines, GoalCheckTwoObstacles());
  EXPECT_TRUE(r.passed) << r.reason;
  EXPECT_THAT(r.reason, HasSubstr("obstacle_0, obstacle_1"));
  lines.push_back({{5, 90}, {20, 95}});
  r = CheckEnclosed(lines, GoalCheckTwoObstacles());
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(r.reason, HasSubstr("stroke group 3 has 1 connected stroke(s)"));
}

// ---- tasks ----

TEST(DrawingTaskTest, GoalTextsAndDispatch) {
  EXPECT_EQ(Info(DrawingGoal::kStar).goal_text, "draw a pentagram star");
  EXPECT_EQ(Info(DrawingGoal::kEnclosed).goal_text, "draw a rectangle that encloses any obstacle");
  EXPECT_EQ(DrawingGoalFromName("letters"), DrawingGoal::kLetters);
  EXPECT_EQ(DrawingGoalFromName("square"), std::nullopt);
  TurtleState s;
  s.obstacles = ArrowScene();
  for (const Segment& l : Arrow({20, 50}, {60, 50}))
    s.drawn_lines.push_back({l.a.x, l.a.y, l.b.x, l.b.y});
  EXPECT_TRUE(CheckGoal(DrawingGoal::kArrow, s).passed);
  EXPECT_FALSE(CheckGoal(DrawingGoal::kStar, s).passed);
  EXPECT_FALSE(CheckGoal(DrawingGoal::kLetters, s).passed);
  EXPECT_FALSE(CheckGoal(DrawingGoal::kEnclosed, s).passed);
}

TEST(DrawingTaskTest, SceneTwinAndPlanValidation) {
  auto a = DrawingSceneForSeed(3);
  auto b = DrawingSceneForSeed(3);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
  EXPECT_EQ(a->obstacles.size(), 5u);
  for (bool embodied : {false, true}) {
    auto twin = MakeDrawingTwin(*a, embodied);
    twin->Reset();
    EXPECT_EQ(twin->Step(Action{"draw_line", {-1.0, 0.0, 0.0, 0.0}}, 0).size(), 1u);
  }
  const Plan good = {Action{"draw_line", {1.0, 2.0, 3.0, 4.0}}};
  EXPECT_TRUE(ValidateDrawingPlan(good, "plan"));
  const Plan bad = {good[0], Action{"remove_obstacle", {std::string("obstacle_0")}}};
  auto r = ValidateDrawingPlan(bad, "plan");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "plan[1]");
  EXPECT_THAT(r.error().message, HasSubstr("remove_obstacle is not available"));
}

}  // namespace
}  // namespace ifl::drawing
