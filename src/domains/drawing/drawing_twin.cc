#include "domains/drawing/drawing_twin.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <string>

#include "domains/drawing/canvas.h"

namespace ifl::drawing {

namespace {

Violation MakeViolation(ViolationKind kind, std::string message,
                        std::vector<std::string> entities = {},
                        std::map<std::string, double> values = {}) {
  return Violation{kind, std::move(message), std::move(entities), std::move(values)};
}

}  // namespace

std::expected<Segment, Violation> ParseDrawLine(const Action& action) {
  if (action.name != "draw_line") {
    Violation v = MakeViolation(ViolationKind::kUnknownAction, "", {action.name});
    if (action.name == "remove_obstacle") {
      v.message =
          "remove_obstacle is not available: obstacles cannot be removed, draw around them "
          "(the only action is draw_line [x1, y1, x2, y2])";
    } else {
      v.message = fmt::format("unknown action '{}': the only action is draw_line [x1, y1, x2, y2]",
                              action.name);
    }
    return std::unexpected(std::move(v));
  }
  if (action.params.size() != 4) {
    return std::unexpected(
        MakeViolation(ViolationKind::kBadArguments,
                      fmt::format("draw_line expects 4 parameters [x1, y1, x2, y2], got {}",
                                  action.params.size()),
                      {"draw_line"}));
  }
  double v[4];
  for (std::size_t i = 0; i < 4; ++i) {
    const double* d = std::get_if<double>(&action.params[i]);
    if (d == nullptr || !std::isfinite(*d)) {
      return std::unexpected(MakeViolation(
          ViolationKind::kBadArguments,
          fmt::format("draw_line parameter {} must be a finite number", i + 1), {"draw_line"}));
    }
    v[i] = *d;
  }
  return Segment{{v[0], v[1]}, {v[2], v[3]}};
}

namespace {

void CheckEndpoint(Point p, int endpoint, std::vector<Violation>& out) {
  auto add = [&](const char* message, const char* axis, double value) {
    out.push_back(MakeViolation(ViolationKind::kOutOfBounds, message, {},
                                {{axis, value}, {"endpoint", endpoint}}));
  };
  if (p.x < kCanvasMin) add(kXBelowMessage, "x", p.x);
  if (p.y < kCanvasMin) add(kYBelowMessage, "y", p.y);
  if (p.x > kCanvasMax) add(kXAboveMessage, "x", p.x);
  if (p.y > kCanvasMax) add(kYAboveMessage, "y", p.y);
}

}  // namespace

void CheckLine(const Segment& line, const std::vector<Obstacle>& obstacles,
               std::vector<Violation>& out) {
  for (const Obstacle& o : obstacles) {
    const double clearance = o.radius + kCollisionMargin;
    if (SegmentWithinDistance(line, o.center(), clearance)) {
      out.push_back(MakeViolation(
          ViolationKind::kCollision, o.name, {o.name},
          {{"distance", SegmentPointDistance(line, o.center())}, {"clearance", clearance}}));
    }
  }
  CheckEndpoint(line.a, 1, out);
  CheckEndpoint(line.b, 2, out);
}

DrawingTwin::DrawingTwin(TurtleState initial) : initial_(std::move(initial)), state_(initial_) {}

void DrawingTwin::Reset() {
  // no action modifies the obstacles, so only the lines need restoring (keeping the capacity)
  state_.drawn_lines.assign(initial_.drawn_lines.begin(), initial_.drawn_lines.end());
}

std::vector<Violation> DrawingTwin::Step(const Action& action, int /*index*/) {
  std::vector<Violation> out;
  auto line = ParseDrawLine(action);
  if (!line) {
    out.push_back(std::move(line).error());
    return out;
  }
  state_.drawn_lines.push_back({line->a.x, line->a.y, line->b.x, line->b.y});
  CheckLine(*line, state_.obstacles, out);
  return out;
}

}  // namespace ifl::drawing
