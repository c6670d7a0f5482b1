// Rigid-body math on Eigen: Vec3, Quat and Pose (a rigid transform), with the Euler
// convention of the PRoC3S protocol: fixed-axis roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll).
#pragma once

#include <Eigen/Geometry>

#include <array>
#include <string>

namespace ifl {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;

// Rotation from roll, pitch, yaw (radians): R = Rz(yaw) * Ry(pitch) * Rx(roll).
Quat QuatFromEuler(double roll, double pitch, double yaw);
// Inverse of QuatFromEuler, with pitch in [-pi/2, pi/2] and roll, yaw in (-pi, pi].
std::array<double, 3> EulerFromQuat(const Quat& q);
// Smallest rotation angle (radians, in [0, pi]) taking a to b.
double AngleBetween(const Quat& a, const Quat& b);

struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();

  static Pose Identity() { return Pose{}; }
  static Pose FromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);
  static Pose Translation(const Vec3& p) { return Pose{p, Quat::Identity()}; }

  // Composition: (this * other) maps other's frame into this pose's parent frame.
  Pose operator*(const Pose& other) const;
  // Exact equality of position and quaternion coefficients.
  bool operator==(const Pose& other) const {
    return position == other.position && orientation.coeffs() == other.orientation.coeffs();
  }
  Vec3 operator*(const Vec3& point) const { return position + orientation * point; }
  Pose Inverse() const;
  Mat3 Rotation() const { return orientation.toRotationMatrix(); }
  std::array<double, 3> Euler() const { return EulerFromQuat(orientation); }

  // "[x, y, z, roll, pitch, yaw]" with the given number of decimals.
  std::string ToString(int decimals = 3) const;
};

}  // namespace ifl
