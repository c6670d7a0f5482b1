// Goal checks of the traps suite (docs/traps.md). Each reads the state after execution and the
// initial scene, as the blocks checks do (blocks/goal_checks.h, whose tolerances they use), and
// names the objects and measures that decided. The side-constraint checks are the base task's
// check plus the constraint, both reported.
#pragma once

#include "domains/task.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace ifl::traps {

using domains::GoalResult;

// A block counts as not moved when its centre ends within this distance (xy) of where it
// started, at the same level.
inline constexpr double kUnmovedXy = 0.01;
// far-tower: the red block stays within kUnmovedXy of its start; each of the four blocks on it
// is within blocks::kTowerOffsetMax (xy) of the red block's centre.
GoalResult CheckFarTower(const sim::Scene& scene, const sim::WorldState& state);
// tight-row: the green block resting in the green bowl (blocks::CheckUnstack's measures).
GoalResult CheckTightRow(const sim::Scene& scene, const sim::WorldState& state);
// bowl-pair: both blue blocks in the blue bowl: centres within blocks::kBowlRadius (xy) of its
// reported centre, 0.015 <= z <= kBowlPairZMax (in the dish, or on the other blue block in it),
// at rest.
inline constexpr double kBowlPairZMax = 0.10;
GoalResult CheckBowlPair(const sim::Scene& scene, const sim::WorldState& state);
// bowl-swap: the green block in the green bowl and the red block in the red bowl, each as
// tight-row's check (within blocks::kBowlRadius of the bowl's centre, resting in the dish).
GoalResult CheckBowlSwap(const sim::Scene& scene, const sim::WorldState& state);
// keep-blue: the green block in the green bowl, and every blue block not moved.
GoalResult CheckKeepBlue(const sim::Scene& scene, const sim::WorldState& state);
// left-half-empty: five blocks in a line (blocks::CheckLine), and no part of any block left at
// x < 0 (every footprint corner at x >= -blocks::kFootprintTolerance).
GoalResult CheckLeftHalfEmpty(const sim::Scene& scene, const sim::WorldState& state);
// table-only: a pyramid (blocks::CheckPyramid), and every block that started on another block
// not moved.
GoalResult CheckTableOnly(const sim::Scene& scene, const sim::WorldState& state);
// crowded-row: the green block in the green bowl (tight-row's check), and every other block
// not moved (back within kUnmovedXy of its start, at the same level).
GoalResult CheckCrowdedRow(const sim::Scene& scene, const sim::WorldState& state);
// raise-can (YCB): after settling (as ycb-stacking's check), the potted meat can is not held,
// touches another object and not the table, its lowest point at least kRaisedCanLift above the
// table, and it moved at most ycb::kStackMaxSettleMove while settling.
inline constexpr double kRaisedCanLift = 0.05;
GoalResult CheckRaisedCan(const sim::Scene& scene, const sim::WorldState& state);

}  // namespace ifl::traps
