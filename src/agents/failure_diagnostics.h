// Computed diagnostics for the Constraint Generator (paper §3.3 step iii, done exactly here
// instead of by the model): for a collision, the action's target object, what is stacked on
// it and what lies near it, with distances; for an unstable placement, the drift and the
// overlap of the placed footprint with its support; and, from the CCSP statistics, the
// sampled ranges of each parameter in failing vs passing samples.
#pragma once

#include <string>
#include <vector>

#include "ccsp/ccsp_statistics.h"
#include "core/action.h"
#include "core/violation.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace ifl::agents {

enum class FailureKind { kProgramError, kInfeasible, kGoalNotMet };
std::string_view ToString(FailureKind kind);

// One failing plan with the violations of its first failing step: a representative CCSP
// sample of a top failure mode, or the executed plan.
struct FailureExample {
  Plan plan;
  int step = -1;
  std::vector<Violation> violations;
};

struct FailureContext {
  FailureKind kind = FailureKind::kProgramError;
  const ccsp::CcspStatistics* statistics = nullptr;  // infeasible (may be null)
  std::vector<FailureExample> examples;
  std::string goal_reason;                       // goal not met
  const sim::WorldState* final_state = nullptr;  // goal not met: after execution
};

// Neighbourhood radius (xy) within which objects count as "near" an action's target.
inline constexpr double kNearRadius = 0.10;

// Plain text, one finding per line; "none" parts are omitted. Deterministic. `scene` is the
// tabletop scene the agents saw (null for drawing: only the parameter statistics and the
// goal reason are described).
std::string ComputeDiagnostics(const sim::Scene* scene, const FailureContext& context);

// The fraction of a block footprint centred at `xy` that rests on the top faces of the
// blocks whose top is at `support_z` (±1 cm), in [0, 1] (axis-aligned squares).
double SupportOverlap(const sim::Scene& scene, const Vec3& placed_centre);

}  // namespace ifl::agents
