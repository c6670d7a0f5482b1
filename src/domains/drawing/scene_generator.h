// Seeded obstacle layouts for the Draw domain (protocol §4.1): circles with radius
// U(min, max), centre U(canvas)², a colour drawn uniformly from the nine names, accepted when
// strictly inside the canvas and disjoint from every accepted circle. Unlike PRoC3S the
// rejection loop is capped and gives an error.
#pragma once

#include "core/error.h"
#include "core/rng.h"
#include "domains/drawing/turtle_state.h"

namespace ifl::drawing {

struct SceneOptions {
  int num_obstacles = 5;
  double min_radius = 4.0;
  double max_radius = 15.0;
  int max_attempts = 100000;  // candidate circles drawn before giving up
};

// Obstacles named obstacle_0..n-1 in acceptance order, no drawn lines. Every draw comes from
// `rng` (per candidate: x, y, radius, colour), so a seed gives one layout, shared by the four
// drawing tasks when the caller derives the Rng from the episode seed alone.
Result<TurtleState> GenerateScene(Rng& rng, const SceneOptions& options = {});

// Whether `state` satisfies the generator's layout rules: every circle strictly inside the
// canvas and the circles pairwise disjoint (touching counts as overlapping).
bool IsValidLayout(const TurtleState& state);

}  // namespace ifl::drawing
