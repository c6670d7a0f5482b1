#include "sim/ur5e.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ranges>
#include <string>
#include <vector>

#include "core/rng.h"

namespace ifl::sim {
namespace {

constexpr double kTol = 1e-9;

// Larger of the position error (m) and the largest rotation-matrix entry difference.
double PoseError(const Pose& a, const Pose& b) {
  return std::max((a.position - b.position).norm(),
                  (a.Rotation() - b.Rotation()).cwiseAbs().maxCoeff());
}

Joints RandomJoints(Rng& rng) {
  Joints q;
  for (std::size_t j = 0; j < 6; ++j) q[j] = rng.Uniform(kJointLower[j], kJointUpper[j]);
  return q;
}

bool WithinLimits(const Joints& q) {
  for (std::size_t j = 0; j < 6; ++j) {
    if (!std::isfinite(q[j]) || q[j] < kJointLower[j] || q[j] > kJointUpper[j]) return false;
  }
  return true;
}

double WrapToPi(double a) { return std::remainder(a, 2 * kPi); }

// Largest joint difference with angles compared modulo 2*pi.
double AngularDistance(const Joints& a, const Joints& b) {
  double d = 0.0;
  for (std::size_t j = 0; j < 6; ++j) d = std::max(d, std::abs(WrapToPi(a[j] - b[j])));
  return d;
}

double Distance(const Joints& a, const Joints& b) {
  double d = 0.0;
  for (std::size_t j = 0; j < 6; ++j) d += (a[j] - b[j]) * (a[j] - b[j]);
  return std::sqrt(d);
}

// The tool pointing straight down, as the pick/place primitives use it (roll 0, pitch pi,
// yaw pi/2 is the protocol's pick orientation).
Pose TopDown(double x, double y, double z, double yaw) {
  return Pose::FromXyzRpy(x, y, z, 0.0, kPi, yaw);
}

// Checks every solution of `tip`: finite, within limits, FK back onto the target.
void ExpectAllSolutionsReach(const Pose& tip, const std::vector<Joints>& sols,
                             const std::string& what) {
  for (const Joints& q : sols) {
    EXPECT_TRUE(WithinLimits(q)) << what;
    EXPECT_LT(PoseError(ForwardKinematics(q), tip), kTol) << what << " target " << tip.ToString(4);
  }
}

// The URDF chain built here from the protocol's joint table with generic rpy/axis-angle
// transforms, independently of the hard-coded matrices in ur5e.cc.
std::vector<Pose> ReferenceChain(const Joints& q) {
  struct Row {
    double x, y, z, roll, pitch, yaw;
    Vec3 axis;
  };
  const Row rows[6] = {
      {0, 0, 0.163, 0, 0, 0, Vec3::UnitZ()},      {0, 0.138, 0, 0, kPi / 2, 0, Vec3::UnitY()},
      {0, -0.131, 0.425, 0, 0, 0, Vec3::UnitY()}, {0, 0, 0.392, 0, kPi / 2, 0, Vec3::UnitY()},
      {0, 0.127, 0, 0, 0, 0, Vec3::UnitZ()},      {0, 0, 0.100, 0, 0, 0, Vec3::UnitY()},
  };
  std::vector<Pose> out;
  Pose f = Pose::FromXyzRpy(0, 0, 0, 0, 0, kPi);
  for (std::size_t i = 0; i < 6; ++i) {
    const Row& r = rows[i];
    f = f * Pose::FromXyzRpy(r.x, r.y, r.z, r.roll, r.pitch, r.yaw) *
        Pose{Vec3::Zero(), Quat(Eigen::AngleAxisd(q[i], r.axis))};
    out.push_back(f);
  }
  f = f * Pose::FromXyzRpy(0, 0.0823, 0, -kPi / 2, 0, 0);
  out.push_back(f);
  out.push_back(f * Pose::Translation(Vec3(0, 0, 0.175)));
  return out;
}

TEST(Ur5eFkTest, LinkFramesFollowTheProtocolUrdf) {
  Rng rng(11);
  for (int i = 0; i < 1000; ++i) {
    const Joints q = RandomJoints(rng);
    const ArmFrames f = ForwardKinematicsFrames(q);
    const std::vector<Pose> ref = ReferenceChain(q);
    const Pose got[8] = {f.shoulder, f.upper_arm, f.forearm, f.wrist1,
                         f.wrist2,   f.wrist3,    f.tool0,   f.tip};
    for (std::size_t k = 0; k < 8; ++k) {
      ASSERT_LT(PoseError(got[k], ref[k]), 1e-12) << "frame " << k << " joints " << i;
    }
    EXPECT_LT(PoseError(ForwardKinematics(q), f.tip), 1e-15);
  }
}

TEST(Ur5eFkTest, UrdfEqualsDhForm) {
  Rng rng(12);
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const Joints q = RandomJoints(rng);
    worst = std::max(worst, PoseError(ForwardKinematics(q), ForwardKinematicsDh(q)));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(Ur5eFkTest, WristThreeOriginIsTheWristCentre) {
  // The IK backs off d6 = 0.0823 + 0.175 from the tip along its z axis to reach wrist_3's
  // origin; collision geometry hangs off the same frames.
  Rng rng(13);
  for (int i = 0; i < 200; ++i) {
    const ArmFrames f = ForwardKinematicsFrames(RandomJoints(rng));
    const Vec3 tip_z = f.tip.Rotation().col(2);
    EXPECT_LT((f.tip.position - (0.0823 + 0.175) * tip_z - f.wrist3.position).norm(), 1e-12);
    EXPECT_LT((f.tip.position - 0.175 * tip_z - f.tool0.position).norm(), 1e-12);
    EXPECT_LT((f.wrist3.position - f.wrist2.position).norm() - 0.100, 1e-12);
    EXPECT_NEAR(f.shoulder.position.z(), 0.163, 1e-12);
  }
}

TEST(Ur5eFkTest, HomeMatchesProtocol) {
  const ArmFrames f = ForwardKinematicsFrames(kHomeJoints);
  // protocol §2.3: tool0 (0.134, -0.492, 0.506), tip (0.134, -0.492, 0.331), tip z down
  EXPECT_NEAR(f.tool0.position.x(), 0.134, 1e-9);
  EXPECT_NEAR(f.tool0.position.y(), -0.492, 1e-9);
  EXPECT_NEAR(f.tool0.position.z(), 0.5057, 1e-9);
  EXPECT_NEAR(f.tip.position.x(), 0.134, 1e-9);
  EXPECT_NEAR(f.tip.position.y(), -0.492, 1e-9);
  EXPECT_NEAR(f.tip.position.z(), 0.3307, 1e-9);
  EXPECT_LT((f.tip.Rotation().col(2) - Vec3(0, 0, -1)).norm(), 1e-12);
  const Pose expected = Pose::FromXyzRpy(0.134, -0.492, 0.3307, kPi, 0, kPi);
  EXPECT_LT(PoseError(f.tip, expected), 1e-9);
  // the gripper mounts at tool0 with the same orientation as the protocol's load pose
  EXPECT_LT(PoseError(Pose{f.tool0.position, f.tool0.orientation},
                      Pose::FromXyzRpy(0.134, -0.492, 0.5057, kPi, 0, kPi)),
            1e-9);
}

TEST(Ur5eIkTest, RoundTripOnRandomJoints) {
  Rng rng(21);
  int poses = 0;
  int solutions = 0;
  for (int i = 0; i < 2000; ++i) {
    const Joints q = RandomJoints(rng);
    const Pose tip = ForwardKinematics(q);
    const std::vector<Joints> sols = InverseKinematicsAll(tip, q);
    ASSERT_FALSE(sols.empty()) << "no solution for FK of joints " << i;
    ExpectAllSolutionsReach(tip, sols, "random joints " + std::to_string(i));
    solutions += static_cast<int>(sols.size());
    ++poses;
    // the generating joints are one of the solutions, and the nearest one to themselves
    if (std::abs(std::sin(q[4])) > 1e-4) {
      const double closest = std::ranges::min(
          sols | std::views::transform([&](const Joints& s) { return AngularDistance(s, q); }));
      EXPECT_LT(closest, 1e-6) << "joints " << i;
      const auto best = InverseKinematics(tip, q);
      ASSERT_TRUE(best.has_value());
      EXPECT_LT(Distance(*best, q), 1e-6) << "joints " << i;
    }
  }
  EXPECT_EQ(poses, 2000);
  EXPECT_GT(solutions, 4 * poses);  // generic poses have up to 8 solutions
}

// Geometric reach of a top-down tip: the wrist centre is d6 = 0.2573 above the tip, its
// horizontal distance from the shoulder plane is sqrt(r^2 - d4^2), and the closest frame 4 can
// get is d5 nearer; the planar chain reaches |a2| + |a3| = 0.817 from the shoulder joint at
// height d1. Returns the margin (m) by which the target is inside that reach.
double TopDownReachMargin(double x, double y, double z) {
  const double r2 = x * x + y * y;
  const double planar = std::sqrt(r2 - 0.134 * 0.134) - 0.100;
  const double height = z + 0.0823 + 0.175 - 0.163;
  return 0.425 + 0.392 - std::hypot(planar, height);
}

TEST(Ur5eIkTest, RoundTripOnTopDownTablePoses) {
  Rng rng(22);
  int solved = 0;
  int out_of_reach = 0;
  for (int i = 0; i < 2000; ++i) {
    const double x = rng.Uniform(-0.3, 0.3);
    const double y = rng.Uniform(-0.8, -0.2);
    const double z = rng.Uniform(0.0, 0.35);
    const Pose tip = TopDown(x, y, z, rng.Uniform(-kPi, kPi));
    const std::vector<Joints> sols = InverseKinematicsAll(tip, kHomeJoints);
    const double margin = TopDownReachMargin(x, y, z);
    if (std::abs(margin) < 1e-6) continue;  // on the boundary: either answer is right
    if (margin < 0) {
      EXPECT_TRUE(sols.empty()) << tip.ToString(4) << " is " << -margin << " m out of reach";
      ++out_of_reach;
      continue;
    }
    ++solved;
    ASSERT_FALSE(sols.empty()) << tip.ToString(4);
    ExpectAllSolutionsReach(tip, sols, "top-down " + std::to_string(i));
    const auto best = InverseKinematics(tip, kHomeJoints);
    ASSERT_TRUE(best.has_value());
    EXPECT_LT(PoseError(ForwardKinematics(*best), tip), kTol);
  }
  EXPECT_GT(solved, 1000);
  EXPECT_GT(out_of_reach, 0);  // the far table corners at hover height (docs/kinematics.md)
}

TEST(Ur5eIkTest, EveryBranchSolvesAGenericPose) {
  const Pose tip = TopDown(0.1, -0.4, 0.2, 0.3);
  const Joints q = kHomeJoints;
  const IkBranches branches = InverseKinematicsBranches(tip, q);
  std::vector<Joints> sols;
  for (const auto& b : branches) {
    ASSERT_TRUE(b.has_value());
    sols.push_back(*b);
  }
  ExpectAllSolutionsReach(tip, sols, "generic pose");
  // the eight branches are eight different arm configurations
  for (std::size_t a = 0; a < sols.size(); ++a) {
    for (std::size_t b = a + 1; b < sols.size(); ++b) {
      EXPECT_GT(AngularDistance(sols[a], sols[b]), 1e-3) << a << " vs " << b;
    }
  }
  EXPECT_EQ(InverseKinematicsAll(tip, q).size(), 8u);
}

TEST(Ur5eIkTest, BranchIndexFollowsTheDocumentedSigns) {
  // home: shoulder 1 (q1 = phi + pi - asin(d4 / r)), wrist 1 (sin q5 < 0), elbow 0 (sin q3 > 0)
  const IkBranches branches =
      InverseKinematicsBranches(ForwardKinematics(kHomeJoints), kHomeJoints);
  ASSERT_TRUE(branches[6].has_value());
  EXPECT_LT(Distance(*branches[6], kHomeJoints), 1e-9);
  Rng rng(23);
  for (int i = 0; i < 200; ++i) {
    const Joints q = RandomJoints(rng);
    const IkBranches bs = InverseKinematicsBranches(ForwardKinematics(q), q);
    for (std::size_t b = 0; b < bs.size(); ++b) {
      if (!bs[b]) continue;
      const Joints& s = *bs[b];
      const bool wrist = (b & 2) != 0;
      const bool elbow = (b & 1) != 0;
      if (std::abs(std::sin(s[4])) > 1e-6) {
        EXPECT_EQ(std::sin(s[4]) < 0, wrist) << b;
      }
      if (std::abs(std::sin(s[2])) > 1e-6) {
        EXPECT_EQ(std::sin(s[2]) < 0, elbow) << b;
      }
    }
  }
}

// The representative of every solution nearest `seed`, by enumerating 2*pi shifts.
double BruteForceNearest(const std::vector<Joints>& sols, const Joints& seed) {
  double best = 1e300;
  for (const Joints& s : sols) {
    double d2 = 0.0;
    for (std::size_t j = 0; j < 6; ++j) {
      double dj = 1e300;
      for (int k = -4; k <= 4; ++k) {
        const double v = s[j] + 2 * kPi * k;
        if (v < kJointLower[j] || v > kJointUpper[j]) continue;
        dj = std::min(dj, std::abs(v - seed[j]));
      }
      d2 += dj * dj;
    }
    best = std::min(best, std::sqrt(d2));
  }
  return best;
}

TEST(Ur5eIkTest, NearestSeedSelectionPicksTheNearest) {
  Rng rng(24);
  int strictly_different = 0;
  for (int i = 0; i < 1000; ++i) {
    const Pose tip = ForwardKinematics(RandomJoints(rng));
    const Joints seed = RandomJoints(rng);
    // solutions with representatives chosen for an unrelated seed
    const std::vector<Joints> others = InverseKinematicsAll(tip, Joints{});
    ASSERT_FALSE(others.empty());
    const auto best = InverseKinematics(tip, seed);
    ASSERT_TRUE(best.has_value());
    EXPECT_TRUE(WithinLimits(*best));
    EXPECT_LT(PoseError(ForwardKinematics(*best), tip), kTol);
    const double want = BruteForceNearest(others, seed);
    EXPECT_NEAR(Distance(*best, seed), want, 1e-7) << "pose " << i;
    // the per-seed representatives differ from the unrelated seed's ones most of the time
    const auto plain = InverseKinematics(tip, Joints{});
    if (plain && Distance(*plain, *best) > 1e-3) ++strictly_different;
  }
  EXPECT_GT(strictly_different, 500);
}

TEST(Ur5eIkTest, RepresentativesStayInsideLimitsForSeedsAtTheEdges) {
  const Pose tip = TopDown(0.1, -0.4, 0.2, 0.3);
  for (const Joints& seed : {kJointLower, kJointUpper, Joints{50, -50, 50, -50, 50, -50}}) {
    const std::vector<Joints> sols = InverseKinematicsAll(tip, seed);
    ASSERT_EQ(sols.size(), 8u);
    ExpectAllSolutionsReach(tip, sols, "edge seed");
  }
  // a seed at the lower limits pulls the representatives down by 2*pi where allowed
  const auto low = InverseKinematics(tip, kJointLower);
  ASSERT_TRUE(low.has_value());
  EXPECT_LT((*low)[0], 0.0);
  EXPECT_LT((*low)[5], 0.0);
}

TEST(Ur5eIkTest, UnreachableTargetsHaveNoSolution) {
  const Pose targets[] = {
      TopDown(1.2, 0.0, 0.3, 0.0),     // beyond the arm's reach
      TopDown(0.0, -0.3, 1.3, 0.0),    // far above
      TopDown(0.0, 0.0, 0.3, 0.0),     // wrist centre on the base axis (closer than d4)
      TopDown(0.05, -0.05, 0.1, 1.0),  // inside the shoulder's d4 cylinder
      Pose::FromXyzRpy(0.0, -1.4, 0.2, kPi / 2, 0, 0),  // beyond reach, tool horizontal
      TopDown(0.3, -0.8, 0.35, kPi / 2),                // far table corner at hover height
  };
  for (const Pose& t : targets) {
    EXPECT_FALSE(InverseKinematics(t, kHomeJoints).has_value()) << t.ToString(3);
    EXPECT_TRUE(InverseKinematicsAll(t, kHomeJoints).empty()) << t.ToString(3);
  }
  const double nan = std::nan("");
  EXPECT_FALSE(InverseKinematics(TopDown(nan, -0.5, 0.1, 0.0), kHomeJoints).has_value());
  EXPECT_FALSE(
      InverseKinematics(Pose{Vec3(0.1, -0.5, 0.1), Quat(0, 0, 0, 0)}, kHomeJoints).has_value());
}

TEST(Ur5eIkTest, NoNanAnywhereOnAShellAroundTheReachBoundary) {
  // targets on spheres near the maximum reach: some solvable, some not, never NaN
  Rng rng(25);
  int solved = 0;
  int unsolved = 0;
  for (int i = 0; i < 2000; ++i) {
    const double radius = rng.Uniform(0.8, 1.3);
    const Vec3 dir = Vec3(rng.Normal(), rng.Normal(), rng.Normal()).normalized();
    const Pose tip{Vec3(0, 0, 0.163) + radius * dir,
                   Quat(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()).normalized()};
    const std::vector<Joints> sols = InverseKinematicsAll(tip, kHomeJoints);
    ExpectAllSolutionsReach(tip, sols, "shell");
    (sols.empty() ? unsolved : solved)++;
  }
  EXPECT_GT(solved, 0);
  EXPECT_GT(unsolved, 0);
}

TEST(Ur5eIkTest, FullyStretchedArmIsSolved) {
  // q3 = 0: the planar chain at its maximum length, cos q3 = 1 up to rounding
  const Joints q = {0.3, -0.4, 0.0, -1.0, 1.2, -0.5};
  const Pose tip = ForwardKinematics(q);
  const auto best = InverseKinematics(tip, q);
  ASSERT_TRUE(best.has_value());
  EXPECT_LT(Distance(*best, q), 1e-6);
  ExpectAllSolutionsReach(tip, InverseKinematicsAll(tip, q), "stretched");
}

TEST(Ur5eIkTest, WristSingularityTakesTheSeedsLastJoint) {
  for (const double q5 : {0.0, kPi, -kPi}) {
    const Joints q = {0.5, -1.0, 1.2, -0.8, q5, 0.3};
    const Pose tip = ForwardKinematics(q);
    for (const double seed6 : {0.3, 1.7, -2.5, 5.0}) {
      Joints seed = q;
      seed[5] = seed6;
      const std::vector<Joints> sols = InverseKinematicsAll(tip, seed);
      ASSERT_FALSE(sols.empty()) << "q5 " << q5 << " seed6 " << seed6;
      ExpectAllSolutionsReach(tip, sols, "singular");
      const auto best = InverseKinematics(tip, seed);
      ASSERT_TRUE(best.has_value());
      EXPECT_NEAR((*best)[5], seed6, 1e-12);
      EXPECT_LT(PoseError(ForwardKinematics(*best), tip), kTol);
      // q4 absorbs the change of q6 (the two axes are aligned)
      if (seed6 == 0.3) {
        EXPECT_LT(Distance(*best, q), 1e-9);
      }
      // coinciding wrist branches are listed once: at most 2 shoulders x 2 elbows + the
      // non-singular shoulder's 4
      EXPECT_LE(sols.size(), 6u);
    }
  }
}

// Twin dependency: a top-down grasp over every point of the table at z 0.02..0.2, in the
// protocol's pick orientation and with the yaw turned.
TEST(Ur5eIkTest, TopDownGraspReachesTheWholeTable) {
  std::vector<std::string> missing;
  int checked = 0;
  for (int ix = 0; ix <= 60; ++ix) {
    for (int iy = 0; iy <= 60; ++iy) {
      const double x = -0.3 + 0.01 * ix;
      const double y = -0.8 + 0.01 * iy;
      for (const double z : {0.02, 0.05, 0.1, 0.15, 0.2}) {
        for (const double yaw : {kPi / 2, 0.0, kPi / 4, -kPi / 4, kPi}) {
          const Pose tip = TopDown(x, y, z, yaw);
          const auto q = InverseKinematics(tip, kHomeJoints);
          ++checked;
          if (!q || PoseError(ForwardKinematics(*q), tip) > kTol) {
            missing.push_back(tip.ToString(2));
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 61 * 61 * 5 * 5);
  EXPECT_TRUE(missing.empty()) << missing.size() << " unreachable, first " << missing.front();
}

// Above z 0.2 the far corners drop out (a pick's hover is z + 0.15): IK agrees with the
// geometric bound at every table point and height up to 0.4, for every yaw tried.
TEST(Ur5eIkTest, TopDownReachMatchesTheGeometricBound) {
  int unreachable = 0;
  for (int ix = 0; ix <= 30; ++ix) {
    for (int iy = 0; iy <= 30; ++iy) {
      const double x = -0.3 + 0.02 * ix;
      const double y = -0.8 + 0.02 * iy;
      for (int iz = 0; iz <= 40; ++iz) {
        const double z = 0.01 * iz;
        const double margin = TopDownReachMargin(x, y, z);
        if (std::abs(margin) < 1e-6) continue;
        for (const double yaw : {kPi / 2, 0.0, 2.0}) {
          const Pose tip = TopDown(x, y, z, yaw);
          const auto q = InverseKinematics(tip, kHomeJoints);
          ASSERT_EQ(q.has_value(), margin > 0) << tip.ToString(3) << " margin " << margin;
          if (q) {
            ASSERT_LT(PoseError(ForwardKinematics(*q), tip), kTol);
          } else {
            ++unreachable;
          }
        }
      }
    }
  }
  EXPECT_GT(unreachable, 0);
  // the corner heights quoted in docs/kinematics.md
  EXPECT_GT(TopDownReachMargin(0.3, -0.8, 0.243), 0.0);
  EXPECT_LT(TopDownReachMargin(0.3, -0.8, 0.245), 0.0);
  EXPECT_GT(TopDownReachMargin(0.0, -0.8, 0.344), 0.0);
  EXPECT_LT(TopDownReachMargin(0.0, -0.8, 0.346), 0.0);
}

}  // namespace
}  // namespace ifl::sim
