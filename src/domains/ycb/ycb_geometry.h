// World-frame geometry of a YCB object's primitive compound at a pose: the axis-aligned box
// of each piece and the lowest point, for scene generation and goal checks.
#pragma once

#include <vector>

#include "core/pose.h"
#include "sim/scene.h"
#include "sim/ycb_shapes.h"

namespace ifl::ycb {

struct Aabb {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  bool Overlaps(const Aabb& o, double margin) const;
};

// One box per piece of the shape (primitive compound or convex mesh pieces) at `pose`.
std::vector<Aabb> PieceBoxes(const sim::YcbShape& shape, const Pose& pose);
// The box around all pieces.
Aabb ObjectBox(const sim::YcbShape& shape, const Pose& pose);
// The lowest z of the shape at `pose` (exact for boxes, spheres and hulls).
double LowestPoint(const sim::YcbShape& shape, const Pose& pose);

// The same for the kind's primitive compound (sim/ycb_objects.h).
std::vector<Aabb> PieceBoxes(sim::ObjectKind kind, const Pose& pose);
Aabb ObjectBox(sim::ObjectKind kind, const Pose& pose);
double LowestPoint(sim::ObjectKind kind, const Pose& pose);

}  // namespace ifl::ycb
