// The world-frame axis-aligned box of a tabletop object at a pose (blocks: the rotated cube;
// bowls: the dish from its floor to its rim; YCB: the box around the primitive compound, or
// around the mesh's convex pieces when the scene simulates real meshes), for goal predicates and
// scene validation.
#pragma once

#include "core/pose.h"
#include "sim/scene.h"

namespace ifl::domains {

struct ObjectBox {
  Vec3 center = Vec3::Zero();
  Vec3 half_extents = Vec3::Zero();
};

ObjectBox BoxOf(sim::ObjectKind kind, const Pose& pose);
// As above, with the geometry the scene's twin simulates: for YCB objects of a scene with
// `ycb_mesh_dir`, the box around the mesh's convex pieces (sim::YcbShapeOf).
ObjectBox BoxOf(const sim::Scene& scene, sim::ObjectKind kind, const Pose& pose);

}  // namespace ifl::domains
