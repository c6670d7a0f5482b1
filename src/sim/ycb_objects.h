// The YCB objects of Arrange-YCB (protocol §3.2): measured extents, centroid offsets, resting
// heights, documented masses, and the compound of MuJoCo primitives (boxes and spheres) the
// twin builds each object from. Every piece is given in the object frame: the mesh's
// volumetric centroid with the mesh axes, z up in the resting orientation.
#pragma once

#include <string_view>
#include <vector>

#include "core/pose.h"
#include "sim/scene.h"

namespace ifl::sim {

struct YcbPiece {
  enum class Shape { kBox, kSphere };
  Shape shape = Shape::kBox;
  Vec3 position = Vec3::Zero();      // piece centre in the object frame
  double yaw = 0.0;                  // rotation about the object's z axis (boxes)
  Vec3 half_extents = Vec3::Zero();  // boxes: half sizes; spheres: (radius, 0, 0)
};

struct YcbObjectInfo {
  ObjectKind kind = ObjectKind::kBanana;
  std::string_view category;    // "banana"
  std::string_view folder;      // "011_banana", the YCB dataset folder
  std::string_view color;       // the protocol's colour label
  Vec3 extents = Vec3::Zero();  // axis-aligned extent of the mesh, x × y × z (m)
  // Mesh bounds relative to the centroid (the object frame).
  Vec3 bounds_min = Vec3::Zero();
  Vec3 bounds_max = Vec3::Zero();
  double com_height = 0.0;  // centroid above the mesh bottom = resting z of the object frame
  double mass = 0.0;        // kg (published YCB masses; PRoC3S uses 0.02 for all)
  std::vector<YcbPiece> pieces;
};

// The table entry of a YCB kind; IFL_CHECK-fails for blocks and bowls.
const YcbObjectInfo& YcbInfo(ObjectKind kind);

// Every YCB kind, in the protocol's table order.
const std::vector<ObjectKind>& YcbKinds();

// Axis-aligned bounds of a piece list in the object frame (for tests and scene generation).
void PiecesAabb(const std::vector<YcbPiece>& pieces, Vec3& lo, Vec3& hi);

}  // namespace ifl::sim
