// The world-frame axis-aligned box of a tabletop object at a pose (blocks: the rotated cube;
// bowls: the dish from its floor to its rim; YCB: the box around the primitive compound), for
// goal predicates and scene validation.
#pragma once

#include "core/pose.h"
#include "sim/scene.h"

namespace ifl::domains {

struct ObjectBox {
  Vec3 center = Vec3::Zero();
  Vec3 half_extents = Vec3::Zero();
};

ObjectBox BoxOf(sim::ObjectKind kind, const Pose& pose);

}  // namespace ifl::domains
