#include "domains/drawing/letter_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "domains/drawing/stroke_graph.h"

namespace ifl::drawing {

GoalCheck CheckLetterM(const std::vector<Segment>& lines, const LetterOptions& options) {
  const StrokeGraph graph(lines, options.join_tolerance);
  const int n = graph.num_strokes();
  if (n != 4) {
    return GoalCheck::Fail(fmt::format(
        "the letter M is 4 straight strokes; the drawing has {} (after joining collinear pieces)",
        n));
  }
  const auto path = graph.Order({0, 1, 2, 3}, /*closed=*/false);
  if (!path) {
    return GoalCheck::Fail(
        "the 4 strokes do not form one connected path (an M is drawn without lifting the pen)");
  }
  std::vector<Point> p;
  for (int j : path->junctions) p.push_back(graph.Position(j));
  if (p[0].x > p[4].x) std::reverse(p.begin(), p.end());
  const double bottom = std::min(p[0].y, p[4].y);
  double lowest = p[0].y;
  double highest = p[0].y;
  for (const Point& q : p) {
    lowest = std::min(lowest, q.y);
    highest = std::max(highest, q.y);
  }
  const double height = highest - lowest;
  if (!(height > options.join_tolerance)) {
    return GoalCheck::Fail("the letter has no height: all its points are at one level");
  }
  const Point up{0.0, 1.0};
  const double left_tilt = AngleDegrees(p[1] - p[0], up);
  const double right_tilt = AngleDegrees(p[3] - p[4], up);
  if (left_tilt > options.max_vertical_tilt_degrees) {
    return GoalCheck::Fail(fmt::format(
        "the left stroke ({:.1f}, {:.1f}) → ({:.1f}, {:.1f}) is {:.0f}° from an upward vertical "
        "(at most {:.0f}°)",
        p[0].x, p[0].y, p[1].x, p[1].y, left_tilt, options.max_vertical_tilt_degrees));
  }
  if (right_tilt > options.max_vertical_tilt_degrees) {
    return GoalCheck::Fail(fmt::format(
        "the right stroke ({:.1f}, {:.1f}) → ({:.1f}, {:.1f}) is {:.0f}° from an upward "
        "vertical (at most {:.0f}°)",
        p[4].x, p[4].y, p[3].x, p[3].y, right_tilt, options.max_vertical_tilt_degrees));
  }
  if (!(p[1].x < p[2].x && p[2].x < p[3].x)) {
    return GoalCheck::Fail(fmt::format(
        "the middle V's bottom ({:.1f}, {:.1f}) is not between the two verticals (x {:.1f} to "
        "{:.1f}); an M reads left to right",
        p[2].x, p[2].y, p[1].x, p[3].x));
  }
  const double depth = std::min(p[1].y, p[3].y) - p[2].y;
  if (depth < options.min_v_depth * height) {
    return GoalCheck::Fail(fmt::format(
        "the middle V is too shallow: its bottom is {:.1f} below the tops, less than {:.0f}% of "
        "the letter height {:.1f}",
        depth, options.min_v_depth * 100, height));
  }
  if (p[2].y < bottom - options.join_tolerance) {
    return GoalCheck::Fail(fmt::format(
        "the middle V reaches below the letter's baseline (y {:.1f} < {:.1f})", p[2].y, bottom));
  }
  if (std::abs(p[1].y - p[3].y) > options.max_level_difference * height ||
      std::abs(p[0].y - p[4].y) > options.max_level_difference * height) {
    return GoalCheck::Fail(fmt::format(
        "the two halves are not level: tops at y {:.1f} and {:.1f}, bottoms at {:.1f} and {:.1f}",
        p[1].y, p[3].y, p[0].y, p[4].y));
  }
  const double width = std::max(p[3].x, p[4].x) - std::min(p[0].x, p[1].x);
  const double aspect = width / height;
  if (aspect < options.min_aspect || aspect > options.max_aspect) {
    return GoalCheck::Fail(fmt::format("the letter's width/height is {:.2f}, outside {:.2f}–{:.2f}",
                                       aspect, options.min_aspect, options.max_aspect));
  }
  return GoalCheck::Pass(fmt::format(
      "the letter M: verticals at x {:.1f} and {:.1f}, V down to ({:.1f}, {:.1f}), height {:.1f}",
      0.5 * (p[0].x + p[1].x), 0.5 * (p[3].x + p[4].x), p[2].x, p[2].y, height));
}

}  // namespace ifl::drawing
