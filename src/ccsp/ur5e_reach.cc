#include "ccsp/ur5e_reach.h"

#include <fmt/core.h>

#include "sim/ur5e.h"

namespace ifl::ccsp {

bool Ur5eReach::Reachable(const Vec3& point, std::string& detail) const {
  if (!point.allFinite()) {
    detail = "not a finite point";
    return false;
  }
  const struct {
    const char* name;
    double dz;
  } poses[] = {{"grasp", pick_offset_}, {"hover", hover_height_}};
  for (const auto& p : poses) {
    if (sim::InverseKinematicsAll(sim::TopDownTip(point + Vec3(0, 0, p.dz))).empty()) {
      detail =
          fmt::format("no IK solution for the top-down {} pose {:.3f} m above it", p.name, p.dz);
      return false;
    }
  }
  detail = "the grasp and hover poses have IK solutions";
  return true;
}

}  // namespace ifl::ccsp
