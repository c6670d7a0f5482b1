// Goal check of "draw a pentagram star": five strokes forming one closed 5-pointed star.
#pragma once

#include <vector>

#include "domains/drawing/geometry.h"
#include "domains/drawing/goal_check.h"

namespace ifl::drawing {

struct StarOptions {
  double join_tolerance = kDefaultJoinTolerance;
  // each point's distance from the points' centroid within this fraction of the mean
  double radius_tolerance = 0.15;
  // each angular gap between neighbouring points within 72° ± this
  double gap_tolerance_degrees = 24.0;
};

// Passes when, after merging collinear pieces, the drawing is exactly 5 strokes joined end to
// end into one closed cycle (every point joins exactly 2 strokes), each stroke properly
// crosses the 2 strokes it does not share a point with, and the 5 points lie on one circle
// about evenly spaced. Stroke order and direction do not matter; a stroke may be drawn in
// pieces or retraced; any other extra stroke fails.
GoalCheck CheckStar(const std::vector<Segment>& lines, const StarOptions& options = {});

}  // namespace ifl::drawing
