// Reachable (docs/constraints.md) for the evaluator: the UR5e's closed-form inverse kinematics
// (sim/ur5e.h) on the poses of the twin's top-down pick at a point — the grasp (pick offset
// below the point) and the hover above it. Exact, no physics: about a microsecond a query.
#pragma once

#include "constraints/robot_queries.h"
#include "sim/twin.h"

namespace ifl::ccsp {

class Ur5eReach final : public constraints::RobotQueries {
 public:
  explicit Ur5eReach(const sim::TwinOptions& options = {})
      : pick_offset_(options.pick_offset), hover_height_(options.hover_height) {}
  bool Reachable(const Vec3& point, std::string& detail) const override;

 private:
  double pick_offset_;
  double hover_height_;
};

}  // namespace ifl::ccsp
