// Reading a grounded plan for the plan predicates and predicting the state it leads to, without
// physics: what the evidence check and the guided sampler's pre-physics rejection evaluate
// constraints on (docs/constraints.md, "Plans").
//
// Tabletop blocks: `pick [x, y, z]` takes the non-bowl object whose centre is nearest to the
// tip (x, y, z - 0.005) within 0.025 m (the twin's attach rule); `place [x, y, z]` moves the
// held object by the tip's displacement (release 0.02 m above the place point) and drops it on
// its support (the highest object top or the table under its centre). YCB: `pick [name, grasp]`
// and `place [name, grasp, pose]` name the object; the place puts its box centre at the pose's
// x, y and drops it likewise. Drawing: `draw_line [x0, y0, x1, y1]` adds a line. A step this
// reading does not understand keeps the state and acts on no object.
#pragma once

#include "constraints/world_view.h"
#include "core/action.h"

namespace ifl::constraints {

struct PlanReading {
  PlanView plan;
  WorldView predicted;  // the state after the plan, as predicted from `initial`
};

PlanReading ReadPlan(const Plan& plan, const WorldView& initial);

}  // namespace ifl::constraints
