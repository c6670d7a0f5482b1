#include "domains/drawing/star_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "domains/drawing/stroke_graph.h"

namespace ifl::drawing {

GoalCheck CheckStar(const std::vector<Segment>& lines, const StarOptions& options) {
  const StrokeGraph graph(lines, options.join_tolerance);
  const int n = graph.num_strokes();
  if (n != 5) {
    return GoalCheck::Fail(fmt::format(
        "a pentagram is 5 straight strokes; the drawing has {} (after joining collinear pieces)",
        n));
  }
  for (int j = 0; j < graph.num_junctions(); ++j) {
    const Point p = graph.Position(j);
    if (graph.Degree(j) == 1) {
      return GoalCheck::Fail(fmt::format(
          "the star is not closed: the stroke end at ({:.1f}, {:.1f}) joins no other stroke", p.x,
          p.y));
    }
    if (graph.Degree(j) > 2) {
      return GoalCheck::Fail(fmt::format(
          "{} stroke ends meet at ({:.1f}, {:.1f}); each point of a pentagram joins exactly 2",
          graph.Degree(j), p.x, p.y));
    }
  }
  std::vector<int> all = {0, 1, 2, 3, 4};
  const auto cycle = graph.Order(all, /*closed=*/true);
  if (!cycle) {
    return GoalCheck::Fail("the strokes do not form one closed path through 5 points");
  }
  // each stroke must cross both strokes it does not share a point with
  const auto& strokes = graph.strokes();
  for (int i = 0; i < n; ++i) {
    int crossings = 0;
    for (int k = 0; k < n; ++k) {
      if (k == i) continue;
      const bool adjacent = graph.JunctionOf(i, 0) == graph.JunctionOf(k, 0) ||
                            graph.JunctionOf(i, 0) == graph.JunctionOf(k, 1) ||
                            graph.JunctionOf(i, 1) == graph.JunctionOf(k, 0) ||
                            graph.JunctionOf(i, 1) == graph.JunctionOf(k, 1);
      if (!adjacent && ProperlyCross(strokes[static_cast<std::size_t>(i)],
                                     strokes[static_cast<std::size_t>(k)])) {
        ++crossings;
      }
    }
    if (crossings != 2) {
      return GoalCheck::Fail(fmt::format(
          "stroke {} crosses {} other stroke(s); in a pentagram each stroke crosses 2 (a closed "
          "path without crossings is a pentagon)",
          i + 1, crossings));
    }
  }
  // the points lie on one circle, about evenly spaced
  Point center{};
  for (int j : cycle->junctions) center = center + graph.Position(j);
  center = 0.2 * center;
  double mean = 0.0;
  double lo = 1e300;
  double hi = 0.0;
  std::vector<double> angles;
  for (int j : cycle->junctions) {
    const Point d = graph.Position(j) - center;
    const double r = Norm(d);
    mean += r / 5.0;
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    angles.push_back(std::atan2(d.y, d.x) * 180.0 / std::numbers::pi);
  }
  if (hi - mean > options.radius_tolerance * mean || mean - lo > options.radius_tolerance * mean) {
    return GoalCheck::Fail(fmt::format(
        "the 5 points are not on one circle: their distances from the centre ({:.1f}, {:.1f}) "
        "range from {:.1f} to {:.1f}, more than {:.0f}% from the mean {:.1f}",
        center.x, center.y, lo, hi, options.radius_tolerance * 100, mean));
  }
  std::sort(angles.begin(), angles.end());
  double min_gap = 360.0;
  double max_gap = 0.0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double gap =
        i + 1 < angles.size() ? angles[i + 1] - angles[i] : angles[0] + 360.0 - angles[i];
    min_gap = std::min(min_gap, gap);
    max_gap = std::max(max_gap, gap);
  }
  if (min_gap < 72.0 - options.gap_tolerance_degrees ||
      max_gap > 72.0 + options.gap_tolerance_degrees) {
    return GoalCheck::Fail(fmt::format(
        "the 5 points are unevenly spaced around the centre: angular gaps from {:.0f}° to "
        "{:.0f}° (a 5-pointed star needs 72° ± {:.0f}°)",
        min_gap, max_gap, options.gap_tolerance_degrees));
  }
  return GoalCheck::Pass(fmt::format(
      "a closed pentagram: 5 strokes, each crossing 2 others, points on a circle of radius "
      "{:.1f} around ({:.1f}, {:.1f})",
      mean, center.x, center.y));
}

}  // namespace ifl::drawing
