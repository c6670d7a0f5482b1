#include "domains/ycb/ycb_geometry.h"

#include <algorithm>

namespace ifl::ycb {

bool Aabb::Overlaps(const Aabb& o, double margin) const {
  return (lo.array() - margin < o.hi.array()).all() && (o.lo.array() - margin < hi.array()).all();
}

std::vector<Aabb> PieceBoxes(const sim::YcbShape& shape, const Pose& pose) {
  std::vector<Aabb> out;
  for (const auto& [lo, hi] : shape.PieceBoxes(pose)) out.push_back({lo, hi});
  return out;
}

Aabb ObjectBox(const sim::YcbShape& shape, const Pose& pose) {
  Aabb box{Vec3::Constant(1e9), Vec3::Constant(-1e9)};
  for (const Aabb& b : PieceBoxes(shape, pose)) {
    box.lo = box.lo.cwiseMin(b.lo);
    box.hi = box.hi.cwiseMax(b.hi);
  }
  return box;
}

double LowestPoint(const sim::YcbShape& shape, const Pose& pose) { return shape.LowestPoint(pose); }

std::vector<Aabb> PieceBoxes(sim::ObjectKind kind, const Pose& pose) {
  return PieceBoxes(*sim::PrimitiveYcbShape(kind), pose);
}

Aabb ObjectBox(sim::ObjectKind kind, const Pose& pose) {
  return ObjectBox(*sim::PrimitiveYcbShape(kind), pose);
}

double LowestPoint(sim::ObjectKind kind, const Pose& pose) {
  return LowestPoint(*sim::PrimitiveYcbShape(kind), pose);
}

}  // namespace ifl::ycb
