#include "domains/drawing/arrow_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "domains/drawing/stroke_graph.h"

namespace ifl::drawing {

namespace {

// The failure to report. Of all readings of the strokes (which two are the head, which is the
// shaft), the most plausible is the one a person would see: two points for the head strokes
// lying on opposite sides of the shaft, one for the shaft being the longest of the three;
// among equally plausible readings the one that got furthest wins.
struct Attempt {
  int plausibility = -2;
  int stage = -1;
  std::string reason;
  void Note(int p, int s, std::string r) {
    if (p > plausibility || (p == plausibility && s > stage)) {
      plausibility = p;
      stage = s;
      reason = std::move(r);
    }
  }
};

}  // namespace

GoalCheck CheckArrow(const std::vector<Segment>& lines, const std::vector<Obstacle>& obstacles,
                     const ArrowOptions& options) {
  if (obstacles.empty()) return GoalCheck::Fail("there is no obstacle to point at");
  double largest_radius = 0.0;
  for (const Obstacle& o : obstacles) largest_radius = std::max(largest_radius, o.radius);
  std::vector<const Obstacle*> targets;
  for (const Obstacle& o : obstacles) {
    if (o.radius == largest_radius) targets.push_back(&o);
  }

  const StrokeGraph graph(lines, options.join_tolerance);
  const int n = graph.num_strokes();
  if (n < 3) {
    return GoalCheck::Fail(fmt::format(
        "an arrow needs a shaft and two head strokes; the drawing has {} stroke(s)", n));
  }
  const auto& strokes = graph.strokes();
  auto seg = [&](int s) -> const Segment& { return strokes[static_cast<std::size_t>(s)]; };
  // the end of stroke s at junction j (0 or 1), or -1
  auto end_at = [&](int s, int j) {
    if (graph.JunctionOf(s, 0) == j) return 0;
    if (graph.JunctionOf(s, 1) == j) return 1;
    return -1;
  };
  auto point = [&](int s, int end) { return end == 0 ? seg(s).a : seg(s).b; };

  Attempt best;
  best.Note(-1, 0, "no two strokes meet at a tip forming an arrowhead");
  for (int tip = 0; tip < graph.num_junctions(); ++tip) {
    const Point t = graph.Position(tip);
    for (int b1 = 0; b1 < n; ++b1) {
      const int e1 = end_at(b1, tip);
      if (e1 < 0 || graph.IsLoop(b1)) continue;
      for (int b2 = b1 + 1; b2 < n; ++b2) {
        const int e2 = end_at(b2, tip);
        if (e2 < 0 || graph.IsLoop(b2)) continue;
        const Point h1 = point(b1, 1 - e1);
        const Point h2 = point(b2, 1 - e2);
        const int h1j = graph.JunctionOf(b1, 1 - e1);
        const int h2j = graph.JunctionOf(b2, 1 - e2);
        // an optional base joining the two barb ends
        int base = -1;
        for (int s = 0; s < n; ++s) {
          if (s == b1 || s == b2) continue;
          if ((end_at(s, h1j) >= 0 && end_at(s, h2j) >= 0) && h1j != h2j) base = s;
        }
        const Point m = 0.5 * (h1 + h2);
        for (int shaft = 0; shaft < n; ++shaft) {
          if (shaft == b1 || shaft == b2 || shaft == base) continue;
          // the shaft's front end: at the tip, or with a base between its midpoint and the tip
          const Segment& sh = seg(shaft);
          int front = end_at(shaft, tip);
          if (front < 0 && base >= 0) {
            const Segment axis{m, t};
            const double da = SegmentPointDistance(axis, sh.a);
            const double db = SegmentPointDistance(axis, sh.b);
            if (std::min(da, db) <= options.join_tolerance) front = da <= db ? 0 : 1;
          }
          if (front < 0) {
            best.Note(-1, 1, "two strokes form a head, but no shaft reaches its tip");
            continue;
          }
          const Point tail = point(shaft, 1 - front);
          if (Distance(tail, t) <= options.join_tolerance) continue;
          const Point d = Normalized(t - tail);
          const bool opposite_sides = Cross(d, h1 - t) * Cross(d, h2 - t) < 0.0;
          const double shaft_length = Distance(tail, t);
          const int plausibility =
              (opposite_sides ? 2 : 0) +
              (shaft_length >= std::max(Distance(h1, t), Distance(h2, t)) ? 1 : 0);
          const double barb = 0.5 * (Distance(h1, t) + Distance(h2, t));
          if (shaft_length < options.min_shaft_to_barb_ratio * barb) {
            best.Note(plausibility, 2,
                      fmt::format("the shaft ({:.1f} long from tail to tip) is shorter than "
                                  "the head strokes ({:.1f})",
                                  shaft_length, barb));
            continue;
          }
          const Point back{-d.x, -d.y};
          const double a1 = AngleDegrees(back, h1 - t);
          const double a2 = AngleDegrees(back, h2 - t);
          if (!opposite_sides || a1 < options.min_barb_angle_degrees ||
              a2 < options.min_barb_angle_degrees || a1 > options.max_barb_angle_degrees ||
              a2 > options.max_barb_angle_degrees) {
            best.Note(plausibility, 3,
                      fmt::format("the head strokes at ({:.1f}, {:.1f}) are at {:.0f}° and {:.0f}° "
                                  "from the shaft{}; each must leave the tip backwards at {:.0f}–"
                                  "{:.0f}°, one on each side",
                                  t.x, t.y, a1, a2, opposite_sides ? "" : " on the same side",
                                  options.min_barb_angle_degrees, options.max_barb_angle_degrees));
            continue;
          }
          if (std::abs(a1 - a2) > options.max_barb_asymmetry_degrees) {
            best.Note(plausibility, 4,
                      fmt::format("the head is lopsided: its strokes are at {:.0f}° and "
                                  "{:.0f}° from the shaft (at most {:.0f}° apart)",
                                  a1, a2, options.max_barb_asymmetry_degrees));
            continue;
          }
          const int extra = n - 3 - (base >= 0 ? 1 : 0);
          if (extra > 0) {
            best.Note(
                plausibility, 5,
                fmt::format("{} stroke(s) are neither the shaft, the head nor its base", extra));
            continue;
          }
          for (const Obstacle* target : targets) {
            const Point to = target->center() - t;
            const double error = Norm(to) > 0.0 ? AngleDegrees(d, to) : 0.0;
            if (error <= options.max_pointing_error_degrees) {
              return GoalCheck::Pass(fmt::format(
                  "an arrow from ({:.1f}, {:.1f}) to ({:.1f}, {:.1f}) points at {} (the largest, "
                  "radius {}) within {:.1f}°",
                  tail.x, tail.y, t.x, t.y, target->name, PythonRound2(target->radius), error));
            }
            best.Note(plausibility, 6,
                      fmt::format("the arrow points {:.1f}° away from {} (the largest "
                                  "obstacle, at ({}, {})); at most {:.0f}° is allowed",
                                  error, target->name, PythonRound2(target->x_pos),
                                  PythonRound2(target->y_pos), options.max_pointing_error_degrees));
          }
        }
      }
    }
  }
  return GoalCheck::Fail(best.reason);
}

}  // namespace ifl::drawing
