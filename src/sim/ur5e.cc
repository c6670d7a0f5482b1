// UR5e kinematics of the protocol's URDF: forward kinematics of the link frames and the
// closed-form inverse kinematics of the tool tip. docs/kinematics.md has the full model; in
// short:
//
// Forward kinematics walks the URDF joint frames (proc3s-protocol.md §2.3):
//   world -> base_link            rpy (0, 0, pi)
//   shoulder_pan   xyz (0, 0, 0.163)                        about z   -> shoulder_link
//   shoulder_lift  xyz (0, 0.138, 0)     rpy (0, pi/2, 0)   about y   -> upper_arm_link
//   elbow          xyz (0, -0.131, 0.425)                   about y   -> forearm_link
//   wrist_1        xyz (0, 0, 0.392)     rpy (0, pi/2, 0)   about y   -> wrist_1_link
//   wrist_2        xyz (0, 0.127, 0)                        about z   -> wrist_2_link
//   wrist_3        xyz (0, 0, 0.100)                        about y   -> wrist_3_link
//   tool0          xyz (0, 0.0823, 0)    rpy (-pi/2, 0, 0)  fixed
//   tool_tip       xyz (0, 0, 0.175)                        fixed
//
// The inverse kinematics uses the standard UR DH form, A_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
// with d = (0.163, 0, 0, 0.134, 0.100, 0.0823 + 0.175), a = (0, -0.425, -0.392, 0, 0, 0),
// alpha = (pi/2, 0, 0, pi/2, -pi/2, 0). For this URDF the correction is the identity: the DH
// base frame is the world frame (the two yaw-pi turns of base_link cancel), the joint offsets
// are zero, the d4 offset is 0.138 - 0.131 + 0.127, DH frame 6 is tool0, and DH frame 5's
// origin is wrist_3_link's origin. ForwardKinematicsDh equals the URDF chain to ~1e-15 on
// random joints (tests/sim/ur5e_test.cc).
//
// Solving T = A1 ... A6 for the tip pose (position p, axes x, y, z):
//   wrist centre     p5 = p - d6 z; joints 2..4 are parallel to z1 = (s1, -c1, 0), and
//                    p5 . z1 = d4, so q1 = phi + asin(d4 / r) [shoulder 0] or
//                    phi + pi - asin(d4 / r) [shoulder 1], with phi, r the polar coordinates
//                    of p5 in the x-y plane (no solution when r < d4).
//   wrist            z1 in tool coordinates is (c6 s5, -s6 s5, c5), so
//                    q5 = atan2(+|s5|, c5) [wrist 0] or atan2(-|s5|, c5) [wrist 1] with
//                    |s5| = hypot(z1 . x, z1 . y), c5 = z1 . z;
//   last joint       q6 = atan2(-(z1 . y) / s5, (z1 . x) / s5); free when |s5| < 1e-9 (the
//                    seed's value is taken).
//   planar 3R chain  frame 4 in the plane of frame 1's x and y axes (NOT x-z, stack-notes §7):
//                    o4 = p5 + d5 (s6 x + c6 y), x4 = c5 (c6 x - s6 y) - s5 z;
//                    X = o4 . x1, Y = o4.z - d1, cos q3 = (X^2 + Y^2 - a2^2 - a3^2) / (2 a2 a3),
//                    q3 = +acos [elbow 0] or -acos [elbow 1],
//                    q2 = atan2(Y, X) - atan2(a3 s3, a2 + a3 c3), q4 = atan2(x4 . y1, x4 . x1)
//                    - q2 - q3.
// Every joint is then moved by a multiple of 2*pi to the representative within its limits
// nearest the seed (the distance is convex in the multiple, so clamping the unconstrained
// optimum to the feasible multiples is exact).
#include "sim/ur5e.h"

#include <algorithm>
#include <cmath>

namespace ifl::sim {
namespace {

// A rigid transform kept as a matrix while chaining (quaternions only at the end).
struct Frame {
  Mat3 r;
  Vec3 p;
};

Frame operator*(const Frame& a, const Frame& b) { return Frame{a.r * b.r, a.p + a.r * b.p}; }

Pose ToPose(const Frame& f) { return Pose{f.p, Quat(f.r).normalized()}; }

Mat3 RotX(double c, double s) {
  Mat3 m;
  m << 1, 0, 0, 0, c, -s, 0, s, c;
  return m;
}
Mat3 RotY(double c, double s) {
  Mat3 m;
  m << c, 0, s, 0, 1, 0, -s, 0, c;
  return m;
}
Mat3 RotZ(double c, double s) {
  Mat3 m;
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

enum class Axis { kY, kZ };

struct UrdfJoint {
  Vec3 xyz;
  Mat3 rot;  // the joint origin's rpy (only 0 or +-pi/2 turns here, written exactly)
  Axis axis;
};

struct UrdfModel {
  Frame world_to_base_link;
  std::array<UrdfJoint, 6> joints;
  Frame wrist3_to_tool0;
  Frame tool0_to_tip;
};

const UrdfModel& Urdf() {
  static const UrdfModel model = [] {
    const Mat3 id = Mat3::Identity();
    const Mat3 pitch_half_pi = RotY(0.0, 1.0);  // rpy (0, pi/2, 0)
    UrdfModel m;
    m.world_to_base_link = Frame{RotZ(-1.0, 0.0), Vec3::Zero()};  // rpy (0, 0, pi)
    m.joints = {{
        {Vec3(0, 0, 0.163), id, Axis::kZ},             // shoulder_pan
        {Vec3(0, 0.138, 0), pitch_half_pi, Axis::kY},  // shoulder_lift
        {Vec3(0, -0.131, 0.425), id, Axis::kY},        // elbow
        {Vec3(0, 0, 0.392), pitch_half_pi, Axis::kY},  // wrist_1
        {Vec3(0, 0.127, 0), id, Axis::kZ},             // wrist_2
        {Vec3(0, 0, 0.100), id, Axis::kY},             // wrist_3
    }};
    m.wrist3_to_tool0 = Frame{RotX(0.0, -1.0), Vec3(0, 0.0823, 0)};  // rpy (-pi/2, 0, 0)
    m.tool0_to_tip = Frame{id, Vec3(0, 0, kTipLength)};
    return m;
  }();
  return model;
}

// World frames of the six moving links, tool0 and the tip, in chain order.
std::array<Frame, 8> UrdfChain(const Joints& q) {
  const UrdfModel& m = Urdf();
  std::array<Frame, 8> out;
  Frame f = m.world_to_base_link;
  for (int i = 0; i < 6; ++i) {
    const UrdfJoint& j = m.joints[static_cast<std::size_t>(i)];
    const double c = std::cos(q[static_cast<std::size_t>(i)]);
    const double s = std::sin(q[static_cast<std::size_t>(i)]);
    const Mat3 motion = j.axis == Axis::kZ ? RotZ(c, s) : RotY(c, s);
    f = Frame{f.r * (j.rot * motion), f.p + f.r * j.xyz};
    out[static_cast<std::size_t>(i)] = f;
  }
  out[6] = f * m.wrist3_to_tool0;
  out[7] = out[6] * m.tool0_to_tip;
  return out;
}

// Standard UR DH parameters of this URDF (see the comment at the top).
constexpr double kD1 = 0.163;
constexpr double kA2 = -0.425;
constexpr double kA3 = -0.392;
constexpr double kD4 = 0.138 - 0.131 + 0.127;
constexpr double kD5 = 0.100;
constexpr double kD6 = 0.0823 + kTipLength;
constexpr std::array<double, 6> kDhA = {0, kA2, kA3, 0, 0, 0};
constexpr std::array<double, 6> kDhD = {kD1, 0, 0, kD4, kD5, kD6};
constexpr std::array<double, 6> kDhSinAlpha = {1, 0, 0, 1, -1, 0};
constexpr std::array<double, 6> kDhCosAlpha = {0, 1, 1, 0, 0, 1};

// Slack on the acos/asin arguments before a target counts as out of reach (rounding only).
constexpr double kReachSlack = 1e-9;
// |sin q5| below this is a wrist singularity: q6 is free and taken from the seed.
constexpr double kWristSingular = 1e-9;

// The representative of `angle` + 2*pi*k within [lo, hi] nearest `seed`, if any.
std::optional<double> NearestRepresentative(double angle, double seed, double lo, double hi) {
  constexpr double kTwoPi = 2 * kPi;
  constexpr double kLimitSlack = 1e-12;
  const double k_min = std::ceil((lo - kLimitSlack - angle) / kTwoPi);
  const double k_max = std::floor((hi + kLimitSlack - angle) / kTwoPi);
  if (k_min > k_max) return std::nullopt;
  const double k = std::clamp(std::round((seed - angle) / kTwoPi), k_min, k_max);
  return std::clamp(angle + kTwoPi * k, lo, hi);
}

double SquaredDistance(const Joints& a, const Joints& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return d;
}

}  // namespace

ArmFrames ForwardKinematicsFrames(const Joints& q) {
  const auto f = UrdfChain(q);
  return ArmFrames{ToPose(f[0]), ToPose(f[1]), ToPose(f[2]), ToPose(f[3]),
                   ToPose(f[4]), ToPose(f[5]), ToPose(f[6]), ToPose(f[7])};
}

Pose ForwardKinematics(const Joints& q) { return ToPose(UrdfChain(q)[7]); }

Pose ForwardKinematicsDh(const Joints& q) {
  Frame f{Mat3::Identity(), Vec3::Zero()};
  for (std::size_t i = 0; i < 6; ++i) {
    const double c = std::cos(q[i]);
    const double s = std::sin(q[i]);
    const double ca = kDhCosAlpha[i];
    const double sa = kDhSinAlpha[i];
    // Rz(q) Tz(d) Tx(a) Rx(alpha)
    Mat3 r;
    r << c, -s * ca, s * sa, s, c * ca, -c * sa, 0, sa, ca;
    f = f * Frame{r, Vec3(kDhA[i] * c, kDhA[i] * s, kDhD[i])};
  }
  return ToPose(f);
}

IkBranches InverseKinematicsBranches(const Pose& tip, const Joints& seed) {
  IkBranches out;
  const double norm = tip.orientation.norm();
  if (!tip.position.allFinite() || !tip.orientation.coeffs().allFinite() || norm < 1e-9) {
    return out;
  }
  const Mat3 rot = tip.orientation.normalized().toRotationMatrix();
  const Vec3 x = rot.col(0);
  const Vec3 y = rot.col(1);
  const Vec3 z = rot.col(2);
  const Vec3& p = tip.position;

  // shoulder: the wrist centre's offset from the arm plane is d4
  const Vec3 p5 = p - kD6 * z;
  const double r = std::hypot(p5.x(), p5.y());
  if (r < kD4 * (1.0 - kReachSlack)) return out;
  const double phi = std::atan2(p5.y(), p5.x());
  const double offset = std::asin(std::min(1.0, kD4 / r));
  const std::array<double, 2> q1s = {phi + offset, phi + kPi - offset};

  for (std::size_t shoulder = 0; shoulder < 2; ++shoulder) {
    const double q1 = q1s[shoulder];
    const double c1 = std::cos(q1);
    const double s1 = std::sin(q1);
    // wrist: z1 = (s1, -c1, 0) in tool coordinates is (c6 s5, -s6 s5, c5); c5 = z1 . z also
    // equals (p . z1 - d4) / d6 because p5 . z1 = d4. Taking |s5| from the tool x, y components
    // keeps q5 exact near the singularity, where acos(c5) would lose half the digits.
    const double z1_x = x.x() * s1 - x.y() * c1;
    const double z1_y = y.x() * s1 - y.y() * c1;
    const double c5 = z.x() * s1 - z.y() * c1;
    const double s5_abs = std::hypot(z1_x, z1_y);
    const bool singular = s5_abs < kWristSingular;

    for (std::size_t wrist = 0; wrist < 2; ++wrist) {
      const double s5 = wrist == 0 ? s5_abs : -s5_abs;
      const double q5 = std::atan2(s5, c5);
      const double q6 =
          singular ? seed[5] : std::atan2(wrist == 0 ? -z1_y : z1_y, wrist == 0 ? z1_x : -z1_x);
      const double c6 = std::cos(q6);
      const double s6 = std::sin(q6);
      // frame 4 from the tool frame
      const Vec3 o4 = p5 + kD5 * (s6 * x + c6 * y);
      const Vec3 x4 = c5 * (c6 * x - s6 * y) - s5 * z;
      const double px = o4.x() * c1 + o4.y() * s1;
      const double py = o4.z() - kD1;
      const double q234 = std::atan2(x4.z(), x4.x() * c1 + x4.y() * s1);
      const double c3_raw = (px * px + py * py - kA2 * kA2 - kA3 * kA3) / (2 * kA2 * kA3);
      if (std::abs(c3_raw) > 1.0 + kReachSlack) continue;
      const double c3 = std::clamp(c3_raw, -1.0, 1.0);
      const double q3_abs = std::acos(c3);

      for (std::size_t elbow = 0; elbow < 2; ++elbow) {
        const double q3 = elbow == 0 ? q3_abs : -q3_abs;
        const double q2 = std::atan2(py, px) - std::atan2(kA3 * std::sin(q3), kA2 + kA3 * c3);
        const double q4 = q234 - q2 - q3;
        const Joints raw = {q1, q2, q3, q4, q5, q6};
        Joints sol;
        bool ok = true;
        for (std::size_t j = 0; j < 6 && ok; ++j) {
          const auto v = NearestRepresentative(raw[j], seed[j], kJointLower[j], kJointUpper[j]);
          if (v) {
            sol[j] = *v;
          } else {
            ok = false;
          }
        }
        if (ok) out[4 * shoulder + 2 * wrist + elbow] = sol;
      }
    }
  }
  return out;
}

std::vector<Joints> InverseKinematicsAll(const Pose& tip, const Joints& seed) {
  constexpr double kSame = 1e-9;
  std::vector<Joints> out;
  out.reserve(kIkBranchCount);
  for (const auto& branch : InverseKinematicsBranches(tip, seed)) {
    if (!branch) continue;
    const bool duplicate = std::any_of(out.begin(), out.end(), [&](const Joints& o) {
      for (std::size_t j = 0; j < 6; ++j) {
        if (std::abs(o[j] - (*branch)[j]) > kSame) return false;
      }
      return true;
    });
    if (!duplicate) out.push_back(*branch);
  }
  return out;
}

std::optional<Joints> InverseKinematics(const Pose& tip, const Joints& seed) {
  std::optional<Joints> best;
  double best_distance = 0.0;
  for (const auto& branch : InverseKinematicsBranches(tip, seed)) {
    if (!branch) continue;
    const double d = SquaredDistance(*branch, seed);
    if (!best || d < best_distance) {
      best = branch;
      best_distance = d;
    }
  }
  return best;
}

Pose TopDownTip(const Vec3& point) {
  return Pose::FromXyzRpy(point.x(), point.y(), point.z(), 0.0, kPi, kPi / 2);
}

}  // namespace ifl::sim
