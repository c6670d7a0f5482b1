// The embodied Draw twin (protocol §4.3): the planar twin's checks, plus a reachability check
// of the UR5e holding the pen. The canvas maps onto the table at 6 mm per unit; each line's
// hover points (0.1 above), endpoints and waypoints at most 0.05 m apart (tip z 0.06, tool
// pointing down) must have an IK solution, or the step reports "IK Failure: ...".
#pragma once

#include <vector>

#include "domains/drawing/canvas.h"
#include "domains/drawing/drawing_twin.h"
#include "sim/ur5e.h"

namespace ifl::drawing {

struct EmbodiedOptions {
  double tip_z = kPenTipZ;
  double hover_height = kPenHoverHeight;
  double waypoint_spacing = 0.05;  // m along the line; <= 0 checks the endpoints only
  // table position of canvas point (0, 0): the protocol's mapping unless a task moves it
  double origin_x = kTableOriginX;
  double origin_y = kTableOriginY;
};

class EmbodiedDrawingTwin final : public sim::PlanSimulator {
 public:
  explicit EmbodiedDrawingTwin(TurtleState initial, EmbodiedOptions options = {});

  // Restores the observed state and the arm's home configuration.
  void Reset() override;
  // Lines with an endpoint off the canvas get only the planar checks (as in PRoC3S: the robot
  // does not move). Otherwise the IK violations come first, then the planar ones. IK is seeded
  // from the previous reachable point, so a plan is checked as one continuous motion.
  std::vector<Violation> Step(const Action& action, int index) override;

  const TurtleState& state() const { return planar_.state(); }
  const sim::Joints& joints() const { return joints_; }

 private:
  DrawingTwin planar_;
  EmbodiedOptions options_;
  sim::Joints joints_ = sim::kHomeJoints;
};

}  // namespace ifl::drawing
