// The drawing canvas of the Draw domain (protocol §4): its bounds, the collision margin
// around obstacles, and the mapping of canvas units onto the tabletop for the embodied twin.
#pragma once

#include "core/pose.h"
#include "domains/drawing/geometry.h"

namespace ifl::drawing {

inline constexpr double kCanvasMin = 0.0;
inline constexpr double kCanvasMax = 100.0;
// A line violates an obstacle when it comes within radius + kCollisionMargin of its centre.
inline constexpr double kCollisionMargin = 1.0;

// Embodied mapping: the canvas spans the table x in [-0.3, 0.3], y in [-0.8, -0.2] (metres),
// 6 mm per canvas unit; the pen tip draws at z 0.06 with the tool pointing down.
inline constexpr double kMetresPerUnit = 0.006;
inline constexpr double kTableOriginX = -0.3;  // table x of canvas x = 0
inline constexpr double kTableOriginY = -0.8;  // table y of canvas y = 0
inline constexpr double kPenTipZ = 0.06;
inline constexpr double kPenHoverHeight = 0.1;  // above the drawing height between lines

bool InsideCanvas(Point p);
// Table position (metres) of canvas point `p` at height z.
Vec3 CanvasToTable(Point p, double z = kPenTipZ);
// The inverse of CanvasToTable in x and y.
Point TableToCanvas(const Vec3& position);
// Tool-tip pose for drawing at canvas point `p`: HOME_EE_POSE's orientation
// (roll pi, pitch 0, yaw -pi/2), tool z axis pointing down.
Pose PenPose(Point p, double z = kPenTipZ);
// The same for a canvas placed elsewhere: its point (0, 0) at table (origin_x, origin_y).
Pose PenPoseAt(Point p, double z, double origin_x, double origin_y);

}  // namespace ifl::drawing
