#include "domains/drawing/geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/check.h"

namespace ifl::drawing {

double Norm(Point p) { return std::hypot(p.x, p.y); }
double Distance(Point p, Point q) { return Norm(p - q); }
double Length(const Segment& s) { return Distance(s.a, s.b); }
Point Midpoint(const Segment& s) { return 0.5 * (s.a + s.b); }

Point Normalized(Point p) {
  const double n = Norm(p);
  IFL_CHECK(n > 0.0, "cannot normalise a zero vector");
  return {p.x / n, p.y / n};
}

double AngleDegrees(Point u, Point v) {
  return std::atan2(std::abs(Cross(u, v)), Dot(u, v)) * 180.0 / std::numbers::pi;
}

bool SegmentWithinDistance(const Segment& s, Point c, double r) {
  const Point d = s.b - s.a;
  const Point w = c - s.a;
  const double r2 = r * r;
  const double along = Dot(w, d);
  // the nearest point is an endpoint when the projection falls outside the segment
  if (along <= 0.0) return Dot(w, w) <= r2;
  const double len2 = Dot(d, d);
  if (along >= len2) {
    const Point wb = c - s.b;
    return Dot(wb, wb) <= r2;
  }
  // interior: |d x w| / |d| <= r, squared and multiplied out
  const double cr = Cross(d, w);
  return cr * cr <= r2 * len2;
}

double SegmentPointDistance(const Segment& s, Point c) {
  const Point d = s.b - s.a;
  const double len2 = Dot(d, d);
  if (len2 == 0.0) return Distance(c, s.a);
  const double t = std::clamp(Dot(c - s.a, d) / len2, 0.0, 1.0);
  return Distance(c, s.a + t * d);
}

namespace {

int Sign(double v) { return (v > 0.0) - (v < 0.0); }

int Orientation(Point a, Point b, Point c) { return Sign(Cross(b - a, c - a)); }

// c lies on the closed segment ab, given that a, b, c are collinear.
bool OnSegment(Point a, Point b, Point c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

}  // namespace

bool ProperlyCross(const Segment& s, const Segment& t) {
  const int o1 = Orientation(s.a, s.b, t.a);
  const int o2 = Orientation(s.a, s.b, t.b);
  const int o3 = Orientation(t.a, t.b, s.a);
  const int o4 = Orientation(t.a, t.b, s.b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

bool SegmentsIntersect(const Segment& s, const Segment& t) {
  const int o1 = Orientation(s.a, s.b, t.a);
  const int o2 = Orientation(s.a, s.b, t.b);
  const int o3 = Orientation(t.a, t.b, s.a);
  const int o4 = Orientation(t.a, t.b, s.b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  if (o1 == 0 && OnSegment(s.a, s.b, t.a)) return true;
  if (o2 == 0 && OnSegment(s.a, s.b, t.b)) return true;
  if (o3 == 0 && OnSegment(t.a, t.b, s.a)) return true;
  if (o4 == 0 && OnSegment(t.a, t.b, s.b)) return true;
  return false;
}

namespace {

constexpr double kMaxMergeAngleDegrees = 10.0;

// The union of two collinear, overlapping or touching segments, or nullopt.
std::optional<Segment> TryMerge(const Segment& s, const Segment& t, double tolerance) {
  const bool s_longer = Length(s) >= Length(t);
  const Segment& longer = s_longer ? s : t;
  const Segment& shorter = s_longer ? t : s;
  const Point u = Normalized(longer.b - longer.a);
  const Point v = Normalized(shorter.b - shorter.a);
  const double angle = AngleDegrees(u, v);
  if (std::min(angle, 180.0 - angle) > kMaxMergeAngleDegrees) return std::nullopt;
  if (std::abs(Cross(u, shorter.a - longer.a)) > tolerance) return std::nullopt;
  if (std::abs(Cross(u, shorter.b - longer.a)) > tolerance) return std::nullopt;
  const double len = Length(longer);
  const double pa = Dot(u, shorter.a - longer.a);
  const double pb = Dot(u, shorter.b - longer.a);
  if (std::max(pa, pb) < -tolerance || std::min(pa, pb) > len + tolerance) return std::nullopt;
  // keep the original coordinates of the two extreme endpoints
  const Point ends[4] = {longer.a, longer.b, shorter.a, shorter.b};
  const double proj[4] = {0.0, len, pa, pb};
  const int lo = static_cast<int>(std::min_element(proj, proj + 4) - proj);
  const int hi = static_cast<int>(std::max_element(proj, proj + 4) - proj);
  // keep the direction of the first segment
  Segment merged{ends[lo], ends[hi]};
  if (Dot(merged.b - merged.a, s.b - s.a) < 0.0) std::swap(merged.a, merged.b);
  return merged;
}

}  // namespace

std::vector<Segment> MergeCollinear(const std::vector<Segment>& segments, double tolerance,
                                    double min_length) {
  std::vector<Segment> out;
  out.reserve(segments.size());
  for (const Segment& s : segments) {
    if (Length(s) > min_length) out.push_back(s);
  }
  bool merged_any = true;
  while (merged_any) {
    merged_any = false;
    for (std::size_t i = 0; i < out.size() && !merged_any; ++i) {
      for (std::size_t j = i + 1; j < out.size(); ++j) {
        if (auto m = TryMerge(out[i], out[j], tolerance)) {
          out[i] = *m;
          out.erase(out.begin() + static_cast<std::ptrdiff_t>(j));
          merged_any = true;
          break;
        }
      }
    }
  }
  return out;
}

Junctions ClusterEndpoints(const std::vector<Segment>& segments, double tolerance) {
  const std::size_t n = segments.size() * 2;
  std::vector<Point> ends(n);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    ends[2 * i] = segments[i].a;
    ends[2 * i + 1] = segments[i].b;
  }
  // union-find over the endpoints
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (Distance(ends[i], ends[j]) <= tolerance) parent[find(i)] = find(j);
    }
  }
  Junctions out;
  out.junction_of_end.assign(n, -1);
  std::vector<int> junction_of_root(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    int& j = junction_of_root[find(i)];
    if (j < 0) {
      j = static_cast<int>(out.junctions.size());
      out.junctions.push_back({});
    }
    out.junctions[static_cast<std::size_t>(j)].ends.push_back(static_cast<int>(i));
    out.junction_of_end[i] = j;
  }
  for (Junction& junction : out.junctions) {
    Point sum{};
    for (int e : junction.ends) sum = sum + ends[static_cast<std::size_t>(e)];
    junction.position = (1.0 / static_cast<double>(junction.ends.size())) * sum;
  }
  return out;
}

bool InsideConvexPolygon(const std::vector<Point>& vertices, Point p) {
  const std::size_t n = vertices.size();
  if (n < 3) return false;
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int o = Orientation(vertices[i], vertices[(i + 1) % n], p);
    if (o == 0) return false;
    if (sign == 0) sign = o;
    if (o != sign) return false;
  }
  return true;
}

}  // namespace ifl::drawing
