// What closing the Robotiq 2F-85 pads at a tip pose would do (docs/ycb.md, "Grasp test"):
// which object lies between the pads, how wide it is there, where the pads touch it, and the
// quasi-static lift test (can two friction pads carry the object's weight and the torque of
// its centroid about the grasp axis?).
#pragma once

#include <string>

namespace ifl::sim {

inline constexpr double kGripperStroke = 0.085;  // m, Robotiq 2F-85 maximum opening

struct GraspAnalysis {
  enum class Outcome {
    kHolds,           // the pads close on the object and the lift test passes
    kNothingBetween,  // no part of the object lies between the pads
    kTooWide,         // the object is wider than the stroke where the pads are
    kOtherObject,     // another object lies between the pads as well
    kUnstable,        // the pads touch, but the object would slip or turn when lifted
  };
  Outcome outcome = Outcome::kNothingBetween;
  double width = 0.0;             // m, widest section of the object between the pads
  bool reaches_past_pad = false;  // part of the object lies outside an open pad's inner face
  std::string other_object;       // kOtherObject: its name
  // Lift test (kHolds / kUnstable): weight, gravity torque about the grasp axis, and what the
  // pads can resist; load = (weight / friction)^2 + (torque / torsion)^2 must be <= 1.
  double weight = 0.0;             // N
  double friction_capacity = 0.0;  // N, 2 * mu * grip force
  double torque = 0.0;             // N·m
  double torsion_capacity = 0.0;   // N·m
  double load = 0.0;
  double com_offset = 0.0;  // m, centroid distance from the grasp axis (horizontal)
};

}  // namespace ifl::sim
