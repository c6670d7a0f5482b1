#include "domains/drawing/canvas.h"

#include <numbers>

namespace ifl::drawing {

bool InsideCanvas(Point p) {
  return p.x >= kCanvasMin && p.x <= kCanvasMax && p.y >= kCanvasMin && p.y <= kCanvasMax;
}

Vec3 CanvasToTable(Point p, double z) {
  return {kTableOriginX + p.x * kMetresPerUnit, kTableOriginY + p.y * kMetresPerUnit, z};
}

Point TableToCanvas(const Vec3& position) {
  return {(position.x() - kTableOriginX) / kMetresPerUnit,
          (position.y() - kTableOriginY) / kMetresPerUnit};
}

Pose PenPose(Point p, double z) {
  const Vec3 t = CanvasToTable(p, z);
  return Pose::FromXyzRpy(t.x(), t.y(), t.z(), std::numbers::pi, 0.0, -std::numbers::pi / 2);
}

}  // namespace ifl::drawing
