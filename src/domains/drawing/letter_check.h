// Goal check of "draw the letter M": four connected strokes, a vertical up, a V down and up
// again between the verticals, and a vertical down, reading left to right.
#pragma once

#include <vector>

#include "domains/drawing/geometry.h"
#include "domains/drawing/goal_check.h"

namespace ifl::drawing {

struct LetterOptions {
  double join_tolerance = kDefaultJoinTolerance;
  // the outer strokes deviate from the canvas y axis by at most this
  double max_vertical_tilt_degrees = 15.0;
  // the V's bottom lies at least this fraction of the letter height below the lower top
  double min_v_depth = 0.2;
  // the two tops (and the two bottoms) differ in height by at most this fraction
  double max_level_difference = 0.25;
  // width / height of the letter
  double min_aspect = 0.25;
  double max_aspect = 4.0;
};

// Passes when, after merging collinear pieces, the drawing is exactly 4 strokes forming one
// open path P0-P1-P2-P3-P4 (in either direction and stroke order), read so that P0 is left of
// P4, with: P0→P1 and P4→P3 going up within the tilt of vertical; P1.x < P2.x < P3.x; P2 at
// least min_v_depth of the height below both tops and not below the baseline; tops and
// bottoms roughly level; and a plausible aspect ratio. Canvas y points up.
GoalCheck CheckLetterM(const std::vector<Segment>& lines, const LetterOptions& options = {});

}  // namespace ifl::drawing
