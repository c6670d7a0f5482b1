// The interface every twin implements, so that plan checking (CCSP) is domain-agnostic:
// the MuJoCo tabletop twin here, the drawing canvas and the YCB twin in domains/.
#pragma once

#include <vector>

#include "core/action.h"
#include "core/violation.h"

namespace ifl::sim {

class PlanSimulator {
 public:
  virtual ~PlanSimulator() = default;

  // Restores the complete initial state (objects, velocities, robot, gripper, attachments).
  virtual void Reset() = 0;
  // Executes one action and returns its violations (empty means the step is feasible).
  // `index` is the action's position in the plan, used only for diagnostics.
  virtual std::vector<Violation> Step(const Action& action, int index) = 0;
};

}  // namespace ifl::sim
