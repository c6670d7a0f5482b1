// far-canvas, the drawing task of the traps suite (docs/traps.md): the paper's canvas moved
// away from the robot, so that in the embodied twin the UR5e holding the pen reaches only its
// near part. The state text (the obstacles) does not show where the canvas lies; a star of the
// asked size drawn in the middle of the canvas has its far points out of reach.
#pragma once

#include "core/error.h"
#include "core/rng.h"
#include "domains/drawing/drawing_instance.h"
#include "domains/drawing/goal_check.h"
#include "domains/drawing/turtle_state.h"

namespace ifl::traps {

// Table y of canvas y = 0 (the protocol's mapping has -0.8): the canvas spans table
// y in [-1.2, -0.6], x in [-0.3, 0.3], 6 mm per unit as before.
inline constexpr double kFarCanvasOriginY = -1.2;
// The star's radius the goal asks for: the mean distance of its five points from their centre
// within kFarCanvasRadius +- kFarCanvasRadiusTolerance (canvas units).
inline constexpr double kFarCanvasRadius = 15.0;
inline constexpr double kFarCanvasRadiusTolerance = 1.5;

// Three obstacles (radius U(4, 8), centre x U(10, 90), y U(8, 22), disjoint, strictly inside
// the canvas), all in the far band of the canvas; named obstacle_0..2; capped rejection
// sampling on the caller's stream.
Result<drawing::TurtleState> GenerateFarCanvasScene(Rng& rng);

// drawing::CheckStar, then the star's radius (as above), then every drawn line inside the
// canvas. The reason names the measure that decided.
drawing::GoalCheck CheckFarCanvas(const drawing::TurtleState& state);

// name "far-canvas", domain "drawing", suite "traps", the goal text, the drawing budget, the
// check and the embodied twin's canvas origin (-0.3, kFarCanvasOriginY).
drawing::DrawingTaskSpec FarCanvasSpec();

}  // namespace ifl::traps
