#include "core/pose.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ifl {

Quat QuatFromEuler(double roll, double pitch, double yaw) {
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

std::array<double, 3> EulerFromQuat(const Quat& q) {
  const Mat3 r = q.normalized().toRotationMatrix();
  const double sp = std::clamp(-r(2, 0), -1.0, 1.0);
  const double pitch = std::asin(sp);
  double roll = 0.0;
  double yaw = 0.0;
  if (std::abs(sp) < 1.0 - 1e-12) {
    roll = std::atan2(r(2, 1), r(2, 2));
    yaw = std::atan2(r(1, 0), r(0, 0));
  } else {
    // gimbal lock: only roll - yaw (or roll + yaw) is determined; put it all in yaw
    yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  return {roll + 0.0, pitch + 0.0, yaw + 0.0};  // + 0.0 turns -0 into 0
}

double AngleBetween(const Quat& a, const Quat& b) {
  const double d = std::abs(a.normalized().dot(b.normalized()));
  return 2.0 * std::acos(std::min(1.0, d));
}

Pose Pose::FromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw) {
  return Pose{Vec3(x, y, z), QuatFromEuler(roll, pitch, yaw)};
}

Pose Pose::operator*(const Pose& other) const {
  return Pose{position + orientation * other.position, (orientation * other.orientation).normalized()};
}

Pose Pose::Inverse() const {
  const Quat inv = orientation.conjugate();
  return Pose{-(inv * position), inv};
}

std::string Pose::ToString(int decimals) const {
  const auto e = Euler();
  return fmt::format("[{:.{}f}, {:.{}f}, {:.{}f}, {:.{}f}, {:.{}f}, {:.{}f}]", position.x(), decimals,
                     position.y(), decimals, position.z(), decimals, e[0], decimals, e[1], decimals,
                     e[2], decimals);
}

}  // namespace ifl
