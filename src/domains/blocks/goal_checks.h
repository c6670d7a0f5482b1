// Programmatic goal checks of the Arrange-Blocks tasks. Each reads the state after execution
// (sim::WorldState: object poses and velocities) and the initial Scene (categories, colours,
// fixtures), and returns pass/fail with one line naming the objects and measured values.
// The tolerances are the constants below; docs/blocks-tasks.md explains them.
#pragma once

#include "domains/task.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace ifl::blocks {

// A block centre counts as resting at level k (1 = on the table) when its z is within
// kLevelTolerance of 0.02 + 0.04 (k - 1). 6 mm: well below half a block, above the 1.5 mm of
// the packing square and the settling error of a physics rest.
inline constexpr double kLevelTolerance = 0.006;
// A block counts as at rest below this linear speed (m/s).
inline constexpr double kRestSpeed = 0.05;
// Pyramid: base centres 0.035-0.05 m apart (touching = 0.04, "nearly" = up to 1 cm gap; a
// little under 0.04 for rotated blocks), the upper block's centre within 0.015 m (xy) of the
// midpoint of the two blocks below it (so it overlaps both by at least 5 mm).
inline constexpr double kBaseDistanceMin = 0.035;
inline constexpr double kBaseDistanceMax = 0.05;
inline constexpr double kTopOffsetMax = 0.015;
// Line: every centre within 1 cm (a quarter block) of the best-fitting straight line.
inline constexpr double kLineResidualMax = 0.01;
// Packing: every footprint corner inside the square, allowing 3 mm of overhang.
inline constexpr double kFootprintTolerance = 0.003;
// Unstack: the green block's centre within 0.05 m (xy) of the bowl's reported centre (the
// dish is ~0.115 m wide) and its z between 0.015 and 0.06 (resting in the dish, below the
// rim at ~0.045 plus half a block).
inline constexpr double kBowlRadius = 0.05;
inline constexpr double kInBowlZMin = 0.015;
inline constexpr double kInBowlZMax = 0.06;
// Tower: each upper block's centre within 0.015 m (xy) of the bottom block's centre.
inline constexpr double kTowerOffsetMax = 0.015;
// reach-corner: the centre within 0.05 m of the x = -0.3 and y = -0.8 edges.
inline constexpr double kCornerDistanceMax = 0.05;
// line-cluttered: the line y = -0.5, centres within 1 cm of it.
inline constexpr double kClutteredLineY = -0.5;

using domains::GoalResult;

// Two blocks resting on the table, touching or nearly, and a third resting on both.
GoalResult CheckPyramid(const sim::Scene& scene, const sim::WorldState& state);
// Five blocks on the table whose centres lie within tolerance of one straight line.
GoalResult CheckLine(const sim::Scene& scene, const sim::WorldState& state);
// Every block's footprint inside the scene's packing square (the fixture's own size).
GoalResult CheckPacking(const sim::Scene& scene, const sim::WorldState& state);
// The green block resting inside the green bowl.
GoalResult CheckUnstack(const sim::Scene& scene, const sim::WorldState& state);

// Hard suite.
// Three table blocks in a row, two blocks each on two adjacent ones, one on those two.
GoalResult CheckPyramid6(const sim::Scene& scene, const sim::WorldState& state);
// Four blocks at levels 1-4, aligned over the bottom one, at rest.
GoalResult CheckTower4(const sim::Scene& scene, const sim::WorldState& state);
// Every footprint inside the square, and no block on another.
GoalResult CheckPackingTight(const sim::Scene& scene, const sim::WorldState& state);
// Five blocks on the table with centres within tolerance of y = -0.5.
GoalResult CheckLineCluttered(const sim::Scene& scene, const sim::WorldState& state);
// The green block on the table within 0.05 m of the x = -0.3 and y = -0.8 edges.
GoalResult CheckReachCorner(const sim::Scene& scene, const sim::WorldState& state);

}  // namespace ifl::blocks
