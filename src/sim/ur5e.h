// Kinematics of the UR5e as the protocol's URDF builds it (joint frames of
// vtamp/models/ur5e/ur5e.urdf; see ../shared/docs/proc3s-protocol.md §2.3): forward kinematics
// of every link frame, and closed-form inverse kinematics of the tool tip (tool0 + 0.175 m
// along tool0's z axis) with all eight branches.
#pragma once

#include <array>
#include <numbers>
#include <optional>
#include <vector>

#include "core/pose.h"

namespace ifl::sim {

using Joints = std::array<double, 6>;

inline constexpr double kPi = std::numbers::pi;
// shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3
inline constexpr Joints kHomeJoints = {kPi / 2, -kPi / 2, kPi / 2, -kPi / 2, 3 * kPi / 2, 0.0};
inline constexpr Joints kJointLower = {-2 * kPi, -2 * kPi, -kPi, -2 * kPi, -2 * kPi, -2 * kPi};
inline constexpr Joints kJointUpper = {2 * kPi, 2 * kPi, kPi, 2 * kPi, 2 * kPi, 2 * kPi};
inline constexpr double kTipLength = 0.175;  // tool0 -> tool tip, along tool0 z

// World poses of the links of the arm (the robot base sits at the world origin).
struct ArmFrames {
  Pose shoulder, upper_arm, forearm, wrist1, wrist2, wrist3, tool0, tip;
};

ArmFrames ForwardKinematicsFrames(const Joints& q);
// World pose of the tool tip.
Pose ForwardKinematics(const Joints& q);
// The same tip pose from the standard UR DH parameters the inverse kinematics is derived from
// (d1 0.163, a2 -0.425, a3 -0.392, d4 0.134, d5 0.100, d6 0.0823 + kTipLength). Equal to
// ForwardKinematics up to rounding; kept separate so tests can hold the two models together.
Pose ForwardKinematicsDh(const Joints& q);

// The eight analytic branches, indexed 4 * shoulder + 2 * wrist + elbow (each bit 0 or 1; see
// docs/kinematics.md for the sign conventions). An entry is empty when that branch cannot
// reach the pose or has no representative within the limits; otherwise it holds the
// representative within limits nearest `seed`. At a wrist singularity (sin q5 ~ 0) q6 is free
// and takes the seed's value. Non-finite input gives no solution.
inline constexpr int kIkBranchCount = 8;
using IkBranches = std::array<std::optional<Joints>, kIkBranchCount>;
IkBranches InverseKinematicsBranches(const Pose& tip, const Joints& seed = kHomeJoints);

// Every joint solution within the limits that puts the tip at `tip` (at most 8 branches; for
// each branch the representative within limits nearest `seed`, angles differing by 2*pi being
// the same pose; branches that coincide, e.g. at a singularity, are listed once).
std::vector<Joints> InverseKinematicsAll(const Pose& tip, const Joints& seed = kHomeJoints);
// The solution nearest `seed` (Euclidean in joint space), or nullopt when the pose is out of
// reach or every branch violates the limits.
std::optional<Joints> InverseKinematics(const Pose& tip, const Joints& seed);

// The tip pose of the protocol's top-down pick and place primitives at `point`: pointing down,
// fingers closing along world y (roll 0, pitch pi, yaw pi/2).
Pose TopDownTip(const Vec3& point);

}  // namespace ifl::sim
