#include "domains/drawing/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ifl::drawing {
namespace {

TEST(GeometryTest, WithinDistanceIsExactAtTangency) {
  // horizontal segment at y = 50, circle centre 10 below: tangent exactly at distance 10
  const Segment s{{0, 50}, {100, 50}};
  EXPECT_TRUE(SegmentWithinDistance(s, {40, 40}, 10.0));
  EXPECT_FALSE(SegmentWithinDistance(s, {40, std::nextafter(40.0, 0.0)}, 10.0));
  EXPECT_TRUE(SegmentWithinDistance(s, {40, std::nextafter(40.0, 100.0)}, 10.0));
}

TEST(GeometryTest, WithinDistanceUsesEndpointsBeyondTheSegment) {
  const Segment s{{0, 0}, {10, 0}};
  // beyond b: distance to (10, 0) is 5 exactly (3-4-5)
  EXPECT_TRUE(SegmentWithinDistance(s, {13, 4}, 5.0));
  EXPECT_FALSE(SegmentWithinDistance(s, {13, 4}, std::nextafter(5.0, 0.0)));
  // before a: the infinite line is at distance 4 but the segment is 5 away
  EXPECT_FALSE(SegmentWithinDistance(s, {-3, 4}, 4.5));
  EXPECT_NEAR(SegmentPointDistance(s, {-3, 4}), 5.0, 1e-12);
  EXPECT_NEAR(SegmentPointDistance(s, {5, -2}), 2.0, 1e-12);
}

TEST(GeometryTest, DegenerateSegmentIsAPoint) {
  const Segment s{{5, 5}, {5, 5}};
  EXPECT_TRUE(SegmentWithinDistance(s, {8, 9}, 5.0));
  EXPECT_FALSE(SegmentWithinDistance(s, {8, 9.001}, 5.0));
}

TEST(GeometryTest, ProperCrossingExcludesSharedEndpointsAndTJunctions) {
  EXPECT_TRUE(ProperlyCross({{0, 0}, {10, 10}}, {{0, 10}, {10, 0}}));
  EXPECT_FALSE(ProperlyCross({{0, 0}, {10, 10}}, {{10, 10}, {20, 0}}));  // shared end
  EXPECT_FALSE(ProperlyCross({{0, 0}, {10, 0}}, {{5, 0}, {5, 10}}));     // T at an end
  EXPECT_FALSE(ProperlyCross({{0, 0}, {10, 0}}, {{5, 0}, {15, 0}}));     // collinear overlap
  EXPECT_TRUE(SegmentsIntersect({{0, 0}, {10, 0}}, {{5, 0}, {5, 10}}));
  EXPECT_TRUE(SegmentsIntersect({{0, 0}, {10, 0}}, {{5, 0}, {15, 0}}));
  EXPECT_FALSE(SegmentsIntersect({{0, 0}, {10, 0}}, {{11, 0}, {15, 0}}));
}

TEST(GeometryTest, MergeCollinearJoinsPiecesAndRetraces) {
  const std::vector<Segment> pieces = {
      {{0, 0}, {4, 0}}, {{10, 0}, {4, 0.2}}, {{20, 20}, {30, 20}}, {{3, 0}, {1, 0}}};
  const auto merged = MergeCollinear(pieces, 0.5);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0], (Segment{{0, 0}, {10, 0}}));
  EXPECT_EQ(merged[1], (Segment{{20, 20}, {30, 20}}));
}

TEST(GeometryTest, MergeCollinearKeepsGapsAndAngles) {
  // a gap of 2 > tolerance, and a 30 degree kink
  const auto gap = MergeCollinear({{{0, 0}, {4, 0}}, {{6, 0}, {10, 0}}}, 0.5);
  EXPECT_EQ(gap.size(), 2u);
  const auto kink = MergeCollinear({{{0, 0}, {10, 0}}, {{10, 0}, {20, 5.77}}}, 0.5);
  EXPECT_EQ(kink.size(), 2u);
  // zero-length pieces are dropped
  EXPECT_EQ(MergeCollinear({{{1, 1}, {1, 1}}}, 0.5).size(), 0u);
}

TEST(GeometryTest, ClusterEndpointsJoinsWithinTolerance) {
  const std::vector<Segment> s = {{{0, 0}, {10, 0}}, {{10.3, 0.1}, {10, 10}}, {{0, 0.9}, {5, 5}}};
  const Junctions j = ClusterEndpoints(s, 1.0);
  EXPECT_EQ(j.junctions.size(), 4u);
  EXPECT_EQ(j.junction_of_end[0], j.junction_of_end[4]);  // (0,0) and (0,0.9)
  EXPECT_EQ(j.junction_of_end[1], j.junction_of_end[2]);  // (10,0) and (10.3,0.1)
  EXPECT_NE(j.junction_of_end[3], j.junction_of_end[5]);
  const Point p = j.junctions[static_cast<std::size_t>(j.junction_of_end[1])].position;
  EXPECT_NEAR(p.x, 10.15, 1e-12);
  EXPECT_NEAR(p.y, 0.05, 1e-12);
}

TEST(GeometryTest, InsideConvexPolygonEitherWinding) {
  const std::vector<Point> square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const std::vector<Point> reversed = {{0, 10}, {10, 10}, {10, 0}, {0, 0}};
  EXPECT_TRUE(InsideConvexPolygon(square, {5, 5}));
  EXPECT_TRUE(InsideConvexPolygon(reversed, {5, 5}));
  EXPECT_FALSE(InsideConvexPolygon(square, {10, 5}));  // on the boundary
  EXPECT_FALSE(InsideConvexPolygon(square, {11, 5}));
}

TEST(GeometryTest, AngleDegrees) {
  EXPECT_NEAR(AngleDegrees({1, 0}, {0, 1}), 90.0, 1e-12);
  EXPECT_NEAR(AngleDegrees({1, 0}, {-1, 0}), 180.0, 1e-12);
  EXPECT_NEAR(AngleDegrees({1, 0}, {1, 1}), 45.0, 1e-12);
}

}  // namespace
}  // namespace ifl::drawing
