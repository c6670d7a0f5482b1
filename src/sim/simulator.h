// The interface every twin implements, so that plan checking (CCSP) is domain-agnostic:
// the MuJoCo tabletop twin here, the drawing canvas and the YCB twin in domains/.
#pragma once

#include <string>
#include <vector>

#include "core/action.h"
#include "core/error.h"
#include "core/pose.h"
#include "core/rng.h"
#include "core/violation.h"

namespace ifl::sim {

// A simulator's grasp sampler (YCB: domains/ycb/grasp_sampler.h), through which CCSP draws the
// values of a program's GraspSampler(object) parameters. Draws are judged in the initial scene
// and are a pure function of `rng` (never of earlier draws or steps), so that CCSP stays
// identical at any thread count. An error means no grasp of `object` was found.
class GraspSource {
 public:
  virtual ~GraspSource() = default;
  virtual Result<Pose> SampleGrasp(const std::string& object, Rng& rng) = 0;
};

class PlanSimulator {
 public:
  virtual ~PlanSimulator() = default;

  // Restores the complete initial state (objects, velocities, robot, gripper, attachments).
  virtual void Reset() = 0;
  // Executes one action and returns its violations (empty means the step is feasible).
  // `index` is the action's position in the plan, used only for diagnostics.
  virtual std::vector<Violation> Step(const Action& action, int index) = 0;
  // The domain's grasp sampler, or null when the domain has none (blocks, drawing).
  virtual GraspSource* grasp_source() { return nullptr; }
};

}  // namespace ifl::sim
