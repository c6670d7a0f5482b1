// What the box world of a WorldView cannot tell: whether the robot reaches a place. The
// constraints module depends on nothing above core, so the evaluator asks this interface
// (EvaluationContext::robot); ccsp/ur5e_reach.h answers it with the UR5e's closed-form IK.
// Without it, Reachable is not checkable.
#pragma once

#include <string>

#include "core/pose.h"

namespace ifl::constraints {

class RobotQueries {
 public:
  virtual ~RobotQueries() = default;
  // Whether the protocol's top-down pick at `point` (world frame, m) has joint solutions within
  // the limits for every pose it moves through; `detail` says which pose failed, or what was
  // checked.
  virtual bool Reachable(const Vec3& point, std::string& detail) const = 0;
};

}  // namespace ifl::constraints
