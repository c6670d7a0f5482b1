// Programmatic goal checks of the Arrange-YCB tasks (PRoC3S has none: its rewards are always
// 1, protocol §7 item 1). Both let the final state settle in the twin first, so a pose that
// only holds while the hand is there does not count.
#pragma once

#include "domains/task.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace ifl::ycb {

inline constexpr double kSettleSeconds = 1.0;
inline constexpr double kStackMinLift = 0.005;  // m: the supported object's bottom above the table
inline constexpr double kStackMaxSettleMove = 0.02;  // m: "stays there" while settling

// YCB-Packing: every object's centre within 0.06 of the table centre (0, -0.5) in x and y,
// touching the table and not held. The reason names the first object that is out and by how
// much, or every object's offsets on success.
domains::GoalResult CheckPackingYcb(const sim::Scene& scene, const sim::WorldState& state);

// YCB-Stacking: some object rests on another: after settling it touches another object, does
// not touch the table, its bottom is at least 5 mm above the table, it moved at most 2 cm
// while settling, and it is not held.
domains::GoalResult CheckStackingYcb(const sim::Scene& scene, const sim::WorldState& state);

// The twin options of both tasks (check mode): YCB gripper (no palm bar), placement check
// always on (drift > 0.1 with rot_scale 0.01), the protocol's pick offset.
sim::TwinOptions YcbTwinOptions();

}  // namespace ifl::ycb
