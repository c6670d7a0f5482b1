#include "domains/ycb/ycb_geometry.h"

#include <algorithm>
#include <cmath>

#include "sim/ycb_objects.h"

namespace ifl::ycb {

namespace {

// Half extents along the world axes and world centre of one piece.
void PieceWorld(const sim::YcbPiece& p, const Pose& pose, Vec3& centre, Vec3& half) {
  centre = pose * p.position;
  if (p.shape == sim::YcbPiece::Shape::kSphere) {
    half = Vec3::Constant(p.half_extents.x());
    return;
  }
  const Mat3 r = pose.Rotation() * Eigen::AngleAxisd(p.yaw, Vec3::UnitZ()).toRotationMatrix();
  half = r.cwiseAbs() * p.half_extents;
}

}  // namespace

bool Aabb::Overlaps(const Aabb& o, double margin) const {
  return (lo.array() - margin < o.hi.array()).all() && (o.lo.array() - margin < hi.array()).all();
}

std::vector<Aabb> PieceBoxes(sim::ObjectKind kind, const Pose& pose) {
  std::vector<Aabb> out;
  for (const auto& p : sim::YcbInfo(kind).pieces) {
    Vec3 c, h;
    PieceWorld(p, pose, c, h);
    out.push_back({c - h, c + h});
  }
  return out;
}

Aabb ObjectBox(sim::ObjectKind kind, const Pose& pose) {
  Aabb box{Vec3::Constant(1e9), Vec3::Constant(-1e9)};
  for (const Aabb& b : PieceBoxes(kind, pose)) {
    box.lo = box.lo.cwiseMin(b.lo);
    box.hi = box.hi.cwiseMax(b.hi);
  }
  return box;
}

double LowestPoint(sim::ObjectKind kind, const Pose& pose) {
  double z = 1e9;
  for (const Aabb& b : PieceBoxes(kind, pose)) z = std::min(z, b.lo.z());
  return z;
}

}  // namespace ifl::ycb
