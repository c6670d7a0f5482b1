// Exact 2-D segment geometry on the drawing canvas: points, segments, point-segment distance,
// crossing tests and the merging of collinear pieces into strokes. Everything the twin and the
// goal checks measure goes through these functions (see docs/drawing.md).
#pragma once

#include <optional>
#include <vector>

namespace ifl::drawing {

struct Point {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Point&) const = default;
};

struct Segment {
  Point a;
  Point b;
  bool operator==(const Segment&) const = default;
};

inline Point operator+(Point p, Point q) { return {p.x + q.x, p.y + q.y}; }
inline Point operator-(Point p, Point q) { return {p.x - q.x, p.y - q.y}; }
inline Point operator*(double s, Point p) { return {s * p.x, s * p.y}; }
inline double Dot(Point p, Point q) { return p.x * q.x + p.y * q.y; }
inline double Cross(Point p, Point q) { return p.x * q.y - p.y * q.x; }
double Norm(Point p);
double Distance(Point p, Point q);
double Length(const Segment& s);
Point Midpoint(const Segment& s);
// Unit vector along p; p must be non-zero.
Point Normalized(Point p);
// Unsigned angle between two non-zero directions, in degrees [0, 180].
double AngleDegrees(Point u, Point v);

// Whether the distance from `c` to the closed segment `s` is at most `r` (touching counts).
// Decided without a square root and without dividing, so a segment tangent to the circle at
// exactly distance r (exactly representable inputs) is classified as touching.
bool SegmentWithinDistance(const Segment& s, Point c, double r);
// Euclidean distance from `c` to the closed segment `s`.
double SegmentPointDistance(const Segment& s, Point c);

// Whether the open interiors of two segments cross at a single point: both endpoints of each
// segment lie strictly on opposite sides of the other's line. Shared endpoints, a T-junction
// at an endpoint and collinear overlaps are not crossings.
bool ProperlyCross(const Segment& s, const Segment& t);
// Whether two closed segments share at least one point (touching and overlap count).
bool SegmentsIntersect(const Segment& s, const Segment& t);

// The segments with length above `min_length`, with collinear pieces that overlap or meet
// (within `tolerance` of each other's line and with a gap of at most `tolerance` along it)
// merged into one maximal segment. Repeats until no pair merges; the result keeps the order of
// the first piece of each stroke. Used so that a line drawn in pieces, or retraced, counts as
// one stroke.
std::vector<Segment> MergeCollinear(const std::vector<Segment>& segments, double tolerance,
                                    double min_length = 1e-6);

// A point shared by segment endpoints: the mean of the endpoints that lie within the join
// tolerance of each other (single-link clustering), and which segment ends meet there.
struct Junction {
  Point position;
  std::vector<int> ends;  // 2 * segment_index + (0 for a, 1 for b)
};

// Clusters the 2n endpoints of `segments` into junctions (endpoints closer than `tolerance`
// are joined transitively). junction_of_end[2 * i + k] is the junction of end k of segment i.
struct Junctions {
  std::vector<Junction> junctions;
  std::vector<int> junction_of_end;
};
Junctions ClusterEndpoints(const std::vector<Segment>& segments, double tolerance);

// Whether `p` lies strictly inside the convex polygon `vertices` (either winding).
bool InsideConvexPolygon(const std::vector<Point>& vertices, Point p);

}  // namespace ifl::drawing
