#include "eval/pose_noise.h"

#include <Eigen/Geometry>

#include "core/check.h"

namespace ifl::eval {

sim::Scene AddPoseNoise(const sim::Scene& truth, const PoseNoiseOptions& options, Rng& rng) {
  IFL_CHECK(options.sigma >= 0.0 && options.yaw_sigma >= 0.0, "noise scales must be >= 0");
  sim::Scene noisy = truth;
  if (options.sigma == 0.0 && options.yaw_sigma == 0.0) return noisy;
  for (auto& object : noisy.objects) {
    Vec3& p = object.pose.position;
    if (options.sigma > 0.0) {
      p.x() += rng.Normal(0.0, options.sigma);
      p.y() += rng.Normal(0.0, options.sigma);
      if (options.perturb_z) p.z() += rng.Normal(0.0, options.sigma);
    }
    if (options.yaw_sigma > 0.0) {
      const double yaw = rng.Normal(0.0, options.yaw_sigma);
      object.pose.orientation =
          (Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) * object.pose.orientation).normalized();
    }
  }
  return noisy;
}

}  // namespace ifl::eval
