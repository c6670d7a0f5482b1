#include "domains/ycb/grasp_sampler.h"

#include <fmt/format.h>

#include <numbers>

#include "sim/ycb_shapes.h"

namespace ifl::ycb {

Pose MakeGrasp(double x, double y, double yaw) {
  return Pose::FromXyzRpy(x, y, kGraspLocalZ, 0.0, std::numbers::pi, yaw);
}

GraspSampler::GraspSampler(std::shared_ptr<const sim::TwinModel> model)
    : model_(model), twin_(std::move(model)) {}

Result<Pose> GraspSampler::Sample(const std::string& object, Rng& rng, int tries) {
  const sim::SceneObject* o = model_->scene().Find(object);
  if (o == nullptr) {
    return MakeError(ErrorCode::kNotFound, fmt::format("no object '{}' in the scene", object));
  }
  // The footprint to draw grasp positions from, in the object frame.
  Vec3 lo(-sim::kBlockSize / 2, -sim::kBlockSize / 2, 0), hi = -lo;
  if (sim::IsYcb(o->kind)) {
    const auto shape = sim::YcbShapeOf(model_->scene(), o->kind);
    lo = shape->bounds_min;
    hi = shape->bounds_max;
  }
  twin_.Reset();
  for (int i = 0; i < tries; ++i) {
    const double x = rng.Uniform(lo.x(), hi.x());
    const double y = rng.Uniform(lo.y(), hi.y());
    const double yaw = rng.Uniform(-std::numbers::pi, std::numbers::pi);
    const Pose grasp = MakeGrasp(x, y, yaw);
    if (!twin_.GraspHolds(object, grasp)) continue;
    // Confirm with the pick itself: reachable, collision-free, and the object is held.
    const auto v = twin_.Step(Action{"pick", {object, grasp}}, 0);
    const bool held = v.empty() && twin_.State().held == object;
    twin_.Reset();
    if (held) {
      last_draws_ = i + 1;
      return grasp;
    }
  }
  return MakeError(ErrorCode::kNotFound,
                   fmt::format("no holding top-down grasp of {} in {} draws", object, tries));
}

}  // namespace ifl::ycb
