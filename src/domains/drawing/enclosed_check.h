// Goal check of "draw a rectangle that encloses any obstacle": a closed rectangle (any
// orientation) that contains at least one obstacle's circle and cuts none.
#pragma once

#include <vector>

#include "domains/drawing/geometry.h"
#include "domains/drawing/goal_check.h"
#include "domains/drawing/obstacle.h"

namespace ifl::drawing {

struct EnclosedOptions {
  double join_tolerance = kDefaultJoinTolerance;
  // every corner is 90° within this
  double corner_tolerance_degrees = 5.0;
};

// Passes when, after merging collinear pieces, every connected group of strokes is a closed
// rectangle (4 strokes in one cycle, 4 right-angled corners), no side of any rectangle
// touches an obstacle's circle (distance from the centre to the side at most the radius;
// touching counts), and at least one obstacle lies inside a rectangle. Several rectangles are
// allowed (one per enclosed obstacle, say); other strokes fail.
GoalCheck CheckEnclosed(const std::vector<Segment>& lines, const std::vector<Obstacle>& obstacles,
                        const EnclosedOptions& options = {});

}  // namespace ifl::drawing
