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

Pose PenPose(Point p, double z) { return PenPoseAt(p, z, kTableOriginX, kTableOriginY); }

Pose PenPoseAt(Point p, double z, double origin_x, double origin_y) {
  return Pose::FromXyzRpy(origin_x + p.x * kMetresPerUnit, origin_y + p.y * kMetresPerUnit, z,
                          std::numbers::pi, 0.0, -std::numbers::pi / 2);
}

}  // namespace ifl::drawing
