#include "domains/drawing/enclosed_check.h"

#include <fmt/format.h>

#include <cmath>

#include "domains/drawing/stroke_graph.h"

namespace ifl::drawing {

GoalCheck CheckEnclosed(const std::vector<Segment>& lines, const std::vector<Obstacle>& obstacles,
                        const EnclosedOptions& options) {
  const StrokeGraph graph(lines, options.join_tolerance);
  if (graph.num_strokes() == 0) return GoalCheck::Fail("nothing is drawn");
  std::vector<std::string> enclosed;
  const auto components = graph.Components();
  for (std::size_t c = 0; c < components.size(); ++c) {
    const auto& group = components[c];
    const std::string which =
        components.size() == 1 ? "the drawing" : fmt::format("stroke group {}", c + 1);
    if (group.size() != 4) {
      return GoalCheck::Fail(fmt::format(
          "{} has {} connected stroke(s); a rectangle is 4 sides (after joining collinear "
          "pieces)",
          which, group.size()));
    }
    const auto cycle = graph.Order(group, /*closed=*/true);
    if (!cycle) {
      return GoalCheck::Fail(fmt::format(
          "{}: the 4 sides do not close into one loop (every corner must join exactly 2 sides)",
          which));
    }
    std::vector<Point> v;
    for (int j : cycle->junctions) v.push_back(graph.Position(j));
    for (std::size_t i = 0; i < 4; ++i) {
      const Point prev = v[(i + 3) % 4];
      const Point next = v[(i + 1) % 4];
      const double corner = AngleDegrees(prev - v[i], next - v[i]);
      if (std::abs(corner - 90.0) > options.corner_tolerance_degrees) {
        return GoalCheck::Fail(fmt::format(
            "{}: the corner at ({:.1f}, {:.1f}) is {:.1f}°, not a right angle (90° ± {:.0f}°)",
            which, v[i].x, v[i].y, corner, options.corner_tolerance_degrees));
      }
    }
    for (const Obstacle& o : obstacles) {
      for (int s : group) {
        const Segment& side = graph.strokes()[static_cast<std::size_t>(s)];
        if (SegmentWithinDistance(side, o.center(), o.radius)) {
          return GoalCheck::Fail(
              fmt::format("{}: the side ({:.1f}, {:.1f}) → ({:.1f}, {:.1f}) cuts {}", which,
                          side.a.x, side.a.y, side.b.x, side.b.y, o.name));
        }
      }
      if (InsideConvexPolygon(v, o.center())) enclosed.push_back(o.name);
    }
  }
  if (enclosed.empty()) {
    return GoalCheck::Fail("the rectangle encloses no obstacle: no obstacle's centre is inside it");
  }
  std::string names;
  for (const std::string& name : enclosed) names += (names.empty() ? "" : ", ") + name;
  return GoalCheck::Pass(
      fmt::format("a closed rectangle encloses {} without touching any obstacle", names));
}

}  // namespace ifl::drawing
