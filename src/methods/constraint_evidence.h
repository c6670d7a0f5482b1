// The evidence check of induced constraints (issue 18, docs/constraints.md "Evidence"): every
// atom the Constraint Generator stated is evaluated on the round's counted CCSP samples
// (parameters, the grounded plan and the state ReadPlan predicts from it) and on the executed
// trace, and reported as a separation ("holds on 0/37 failing and 1/1 passing samples").
// A constraint the evidence contradicts is flagged.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "constraints/constraint.h"
#include "constraints/evaluator.h"
#include "core/json.h"
#include "domains/task_instance.h"
#include "methods/plan_check.h"

namespace ifl::methods {

struct ConstraintEvidence {
  std::string constraint;     // the atom as printed
  std::string where;          // its location ("constraint:1:col")
  bool checkable = false;     // on at least one sample or the trace
  std::string not_checkable;  // when not checkable anywhere: why, with the location
  std::int64_t failing = 0, failing_checked = 0, failing_holds = 0;
  std::int64_t passing = 0, passing_checked = 0, passing_holds = 0;
  std::optional<bool> trace;  // on the executed trace (when there is one and it is checkable)
  bool contradicted = false;
  std::string contradiction;  // why

  // "holds on 0/37 failing and 1/1 passing samples; executed trace: false"
  std::string Summary() const;
};

// Roles the diagnosis names: "?block_a = object_3", "?top: object_5", "?b -> object_1" (the
// object must be one of `objects`).
std::map<std::string, std::string> RolesFromDiagnosis(std::string_view text,
                                                      const std::vector<std::string>& objects);

// The evaluator's view of the instance's observed initial state (tabletop or drawing).
constraints::WorldView InitialView(const domains::TaskInstance& instance);
// The robot's reach for Reachable: the UR5e's (ccsp/ur5e_reach.h) on tabletop tasks, null on
// drawing (the pen's canvas is not the arm's workspace).
std::shared_ptr<const constraints::RobotQueries> RobotOf(const domains::TaskInstance& instance);

// Evaluates every atom of `constraint` on check.ccsp->samples (needs keep_samples) and on the
// executed trace. Roles bind by `roles`; the others are quantified over distinct objects.
// Contradicted: (a) it holds on every checkable failing sample (it excludes none of the
// failures); (b) the round had passing samples and no goal miss, and it holds on a larger
// share of the failing samples than of the passing ones; (c) the goal was not met and it holds
// on the executed trace.
std::vector<ConstraintEvidence> CheckEvidence(const constraints::Constraint& constraint,
                                              std::string_view text, const PlanCheck& check,
                                              const domains::TaskInstance& instance,
                                              const std::map<std::string, std::string>& roles);

// The block the planner's revision prompt and the trace receive.
std::string EvidenceText(const std::vector<ConstraintEvidence>& evidence);
Json ToJson(const ConstraintEvidence& evidence);

}  // namespace ifl::methods
