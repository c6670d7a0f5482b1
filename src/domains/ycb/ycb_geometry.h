// World-frame geometry of a YCB object's primitive compound at a pose: the axis-aligned box
// of each piece and the lowest point, for scene generation and goal checks.
#pragma once

#include <vector>

#include "core/pose.h"
#include "sim/scene.h"

namespace ifl::ycb {

struct Aabb {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  bool Overlaps(const Aabb& o, double margin) const;
};

// One box per piece of the kind's compound (sim/ycb_objects.h) at `pose`.
std::vector<Aabb> PieceBoxes(sim::ObjectKind kind, const Pose& pose);

// The box around all pieces.
Aabb ObjectBox(sim::ObjectKind kind, const Pose& pose);

// The lowest z of the compound at `pose` (exact for boxes and spheres).
double LowestPoint(sim::ObjectKind kind, const Pose& pose);

}  // namespace ifl::ycb
