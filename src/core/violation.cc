#include "core/violation.h"

namespace ifl {

std::string_view ToString(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::kCollision: return "collision";
    case ViolationKind::kIkFailure: return "ik_failure";
    case ViolationKind::kUnstablePlacement: return "unstable_placement";
    case ViolationKind::kUnstableGrasp: return "unstable_grasp";
    case ViolationKind::kInfeasibleGrasp: return "infeasible_grasp";
    case ViolationKind::kOutOfBounds: return "out_of_bounds";
    case ViolationKind::kNotHolding: return "not_holding";
    case ViolationKind::kUnknownAction: return "unknown_action";
    case ViolationKind::kBadArguments: return "bad_arguments";
  }
  return "unknown";
}

Json ToJson(const Violation& v) {
  Json values = Json::object();
  for (const auto& [k, x] : v.values) values[k] = x;
  return Json{{"kind", ToString(v.kind)},
              {"message", v.message},
              {"entities", v.entities},
              {"values", values}};
}

}  // namespace ifl
