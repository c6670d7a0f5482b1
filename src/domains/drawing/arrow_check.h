// Goal check of "draw an arrow pointing to the largest object": a shaft and a two-sided
// head whose tip points at the obstacle with the largest radius.
#pragma once

#include <vector>

#include "domains/drawing/geometry.h"
#include "domains/drawing/goal_check.h"
#include "domains/drawing/obstacle.h"

namespace ifl::drawing {

struct ArrowOptions {
  double join_tolerance = kDefaultJoinTolerance;
  // angle between the arrow's direction (tail to tip) and the tip-to-centre direction
  double max_pointing_error_degrees = 15.0;
  // angle of each head stroke from the backward shaft direction
  double min_barb_angle_degrees = 10.0;
  double max_barb_angle_degrees = 75.0;
  // the two head strokes' angles may differ by at most this (a roughly symmetric head)
  double max_barb_asymmetry_degrees = 30.0;
  // the shaft is at least this many times the mean head-stroke length
  double min_shaft_to_barb_ratio = 1.0;
};

// Passes when, after merging collinear pieces, the strokes are a shaft, two head strokes and
// optionally a base closing the head into a triangle, and nothing else: the head strokes meet
// at the tip, each leaves it backwards on its own side of the shaft; the shaft ends at the tip
// (or, with a base, anywhere from the base's midpoint to the tip), is aligned with the head
// within the asymmetry allowance and is long enough; and the direction tail → tip points at
// the largest obstacle (any of equal largest) within the pointing error. Stroke order and
// direction do not matter.
GoalCheck CheckArrow(const std::vector<Segment>& lines, const std::vector<Obstacle>& obstacles,
                     const ArrowOptions& options = {});

}  // namespace ifl::drawing
