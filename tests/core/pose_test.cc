#include "core/pose.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/rng.h"

namespace ifl {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(PoseTest, EulerConventionIsFixedAxisXyz) {
  // yaw pi/2 alone maps x to y
  const Quat q = QuatFromEuler(0, 0, kPi / 2);
  EXPECT_TRUE((q * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-12));
  // R = Rz Ry Rx: roll applied first
  const Quat r = QuatFromEuler(kPi / 2, 0, kPi / 2);
  EXPECT_TRUE((r * Vec3::UnitY()).isApprox(Vec3::UnitZ(), 1e-12));
  EXPECT_TRUE((r * Vec3::UnitZ()).isApprox(Vec3::UnitX(), 1e-12));
}

TEST(PoseTest, EulerRoundTrip) {
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const double roll = rng.Uniform(-3.1, 3.1), pitch = rng.Uniform(-1.5, 1.5),
                 yaw = rng.Uniform(-3.1, 3.1);
    const auto e = EulerFromQuat(QuatFromEuler(roll, pitch, yaw));
    EXPECT_NEAR(e[0], roll, 1e-9);
    EXPECT_NEAR(e[1], pitch, 1e-9);
    EXPECT_NEAR(e[2], yaw, 1e-9);
  }
}

TEST(PoseTest, ComposeAndInverse) {
  const Pose a = Pose::FromXyzRpy(0.1, -0.5, 0.2, 0.3, -0.2, 1.0);
  const Pose b = Pose::FromXyzRpy(-0.3, 0.05, 0.0, 0.0, kPi, 0.4);
  const Pose id = a * a.Inverse();
  EXPECT_LT(id.position.norm(), 1e-12);
  EXPECT_LT(AngleBetween(id.orientation, Quat::Identity()), 1e-7);
  const Vec3 p(0.01, 0.02, 0.03);
  EXPECT_TRUE(((a * b) * p).isApprox(a * (b * p), 1e-12));
}

TEST(PoseTest, AngleBetween) {
  EXPECT_NEAR(AngleBetween(Quat::Identity(), QuatFromEuler(0, 0, 0.5)), 0.5, 1e-9);
  EXPECT_NEAR(AngleBetween(QuatFromEuler(kPi, 0, 0), Quat::Identity()), kPi, 1e-7);
}

TEST(PoseTest, ToStringRounds) {
  EXPECT_EQ(Pose::FromXyzRpy(0.123456, -0.5, 0.02, 0, 0, 0).ToString(2),
            "[0.12, -0.50, 0.02, 0.00, 0.00, 0.00]");
}

}  // namespace
}  // namespace ifl
