#include "domains/object_box.h"

#include <limits>

#include "domains/ycb/ycb_geometry.h"
#include "sim/ycb_shapes.h"

namespace ifl::domains {

namespace {
// The bowl of the twin (sim/twin.cc): floor 0.020 m below the reported pose, rim 0.015 m above
// it, inner rim radius 0.055 m.
constexpr double kBowlBottom = -0.020;
constexpr double kBowlRim = 0.015;
constexpr double kBowlRadius = 0.055;
}  // namespace

ObjectBox BoxOf(sim::ObjectKind kind, const Pose& pose) {
  ObjectBox box;
  switch (kind) {
    case sim::ObjectKind::kBlock:
      box.center = pose.position;
      box.half_extents = pose.Rotation().cwiseAbs() * Vec3::Constant(sim::kBlockSize / 2);
      return box;
    case sim::ObjectKind::kBowl:
      box.center = pose.position + Vec3(0, 0, (kBowlBottom + kBowlRim) / 2);
      box.half_extents = Vec3(kBowlRadius, kBowlRadius, (kBowlRim - kBowlBottom) / 2);
      return box;
    default: {
      const ycb::Aabb aabb = ycb::ObjectBox(kind, pose);
      box.center = (aabb.lo + aabb.hi) / 2;
      box.half_extents = (aabb.hi - aabb.lo) / 2;
      return box;
    }
  }
}

ObjectBox BoxOf(const sim::Scene& scene, sim::ObjectKind kind, const Pose& pose) {
  if (scene.ycb_mesh_dir.empty() || !sim::IsYcb(kind)) return BoxOf(kind, pose);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const auto& [piece_lo, piece_hi] : sim::YcbShapeOf(scene, kind)->PieceBoxes(pose)) {
    lo = lo.cwiseMin(piece_lo);
    hi = hi.cwiseMax(piece_hi);
  }
  return {.center = (lo + hi) / 2, .half_extents = (hi - lo) / 2};
}

}  // namespace ifl::domains
