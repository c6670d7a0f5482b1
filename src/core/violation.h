// A constraint violation found while stepping a plan through a twin.
//
// Each violation carries the protocol's exact text (what PRoC3S-style feedback quotes, e.g.
// "[Twin] Collision detected between object_5 object gripper finger") and a structured record
// (kind, entities, measured values) for the constraint generator and the statistics.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/json.h"

namespace ifl {

enum class ViolationKind {
  kCollision,          // robot, gripper or held object touches a scene object
  kIkFailure,          // no joint solution within limits reaches the waypoint
  kUnstablePlacement,  // the released object drifted beyond the threshold
  kUnstableGrasp,      // the object slipped during the lift test
  kInfeasibleGrasp,    // nothing between the pads, or too wide for the stroke
  kOutOfBounds,        // a target outside the workspace / canvas
  kNotHolding,         // place without a held object
  kUnknownAction,      // a skill the domain does not offer
  kBadArguments,       // wrong arity or types for a skill
};

std::string_view ToString(ViolationKind kind);

struct Violation {
  ViolationKind kind = ViolationKind::kCollision;
  std::string message;                    // the protocol's exact string
  std::vector<std::string> entities;      // e.g. {"object_5", "gripper finger"}
  std::map<std::string, double> values;   // e.g. {"penetration": 0.004}, {"drift": 0.07}

  bool operator==(const Violation&) const = default;
};

Json ToJson(const Violation& v);

}  // namespace ifl
