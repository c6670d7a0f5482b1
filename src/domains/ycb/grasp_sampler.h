// Top-down grasps that hold: RavenGrasp values (object frame, roll 0, pitch pi, yaw, position
// (x, y, +0.005) as the protocol's GraspSampler, §1.4) drawn over the object's footprint and
// kept only when the twin's grasp test says the pads close on the object (at most 85 mm
// apart, nothing else between them, not reaching past a pad) and the lift test passes, and
// the pick itself, run in the twin from the initial state, is feasible and holds the object.
#pragma once

#include <memory>
#include <string>

#include "core/error.h"
#include "core/pose.h"
#include "core/rng.h"
#include "sim/twin.h"

namespace ifl::ycb {

inline constexpr double kGraspLocalZ = 0.005;  // the protocol's local (0, 0, -0.005) under pitch pi
inline constexpr int kGraspTries = 400;

// The RavenGrasp (x, y, 0.005, 0, pi, yaw) in the object frame.
Pose MakeGrasp(double x, double y, double yaw);

class GraspSampler {
 public:
  // Grasps are judged in `model`'s initial scene (other objects count as obstacles between
  // the pads).
  explicit GraspSampler(std::shared_ptr<const sim::TwinModel> model);

  // A grasp of `object` that holds; an error naming the object after `tries` rejected draws
  // (e.g. an object wider than the stroke in every direction) or for an unknown object.
  Result<Pose> Sample(const std::string& object, Rng& rng, int tries = kGraspTries);

  // How many draws the last successful Sample needed (1 = the first).
  int last_draws() const { return last_draws_; }

 private:
  std::shared_ptr<const sim::TwinModel> model_;
  sim::Twin twin_;
  int last_draws_ = 0;
};

}  // namespace ifl::ycb
