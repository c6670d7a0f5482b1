// The planning twin of the Draw domain (protocol §4.2, with its bugs fixed): it steps
// draw_line [x1, y1, x2, y2] actions on the canvas and reports, for the new line only, every
// obstacle it comes within radius + 1 of (message: the obstacle's name) and every endpoint
// outside [0, 100]². remove_obstacle is not offered: any action but draw_line is a violation.
#pragma once

#include <expected>
#include <vector>

#include "core/action.h"
#include "core/violation.h"
#include "domains/drawing/turtle_state.h"
#include "sim/simulator.h"

namespace ifl::drawing {

// The line of a draw_line action, or the violation (unknown action, bad arguments) that
// rejects it. Shared by the planar and the embodied twin.
std::expected<Segment, Violation> ParseDrawLine(const Action& action);

// The violations of drawing `line` over `obstacles`: one kCollision per obstacle whose
// radius + kCollisionMargin disc the closed segment touches (exact, touching counts), in
// obstacle order, then one kOutOfBounds per endpoint coordinate outside the canvas.
void CheckLine(const Segment& line, const std::vector<Obstacle>& obstacles,
               std::vector<Violation>& out);

// The bounds messages (correctly worded; PRoC3S says "above environment minimum of 100").
inline constexpr const char* kXBelowMessage = "x coordinate below environment minimum of 0";
inline constexpr const char* kYBelowMessage = "y coordinate below environment minimum of 0";
inline constexpr const char* kXAboveMessage = "x coordinate above environment maximum of 100";
inline constexpr const char* kYAboveMessage = "y coordinate above environment maximum of 100";

class DrawingTwin final : public sim::PlanSimulator {
 public:
  // `initial` is the observed state; its drawn lines (if any) are kept by Reset().
  explicit DrawingTwin(TurtleState initial);

  void Reset() override;
  // A draw_line is appended to the drawn lines even when it violates (as in PRoC3S), so the
  // goal checks see what was drawn; a rejected action draws nothing.
  std::vector<Violation> Step(const Action& action, int index) override;

  const TurtleState& state() const { return state_; }
  const TurtleState& initial() const { return initial_; }

 private:
  TurtleState initial_;
  TurtleState state_;
};

}  // namespace ifl::drawing
