// The description of a tabletop scene: what the twin is built from and what a task's
// generator produces. A Scene is a plain value; the twin never modifies it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/pose.h"

namespace ifl::sim {

// Workspace of the Arrange-Blocks / Arrange-YCB protocol (metres, world frame).
inline constexpr double kTableXMin = -0.3;
inline constexpr double kTableXMax = 0.3;
inline constexpr double kTableYMin = -0.8;
inline constexpr double kTableYMax = -0.2;
inline constexpr double kTableTopZ = 0.0;
inline constexpr double kBlockSize = 0.04;  // cube edge
inline constexpr double kBlockMass = 0.5;   // kg

// Blocks and bowls (Arrange-Blocks) and the YCB objects of Arrange-YCB (ycb_objects.h).
enum class ObjectKind {
  kBlock,
  kBowl,
  kBanana,
  kStrawberry,
  kPottedMeatCan,
  kApple,
  kPear,
  kPowerDrill,
};

// True for the YCB categories.
constexpr bool IsYcb(ObjectKind kind) {
  return kind != ObjectKind::kBlock && kind != ObjectKind::kBowl;
}

// The protocol's category name: "block", "bowl", "banana", "strawberry", "potted_meat_can",
// "apple", "pear", "power_drill".
std::string_view ObjectKindName(ObjectKind kind);
// Inverse of ObjectKindName; nullopt for an unknown name.
std::optional<ObjectKind> ObjectKindFromName(std::string_view name);

using Rgba = std::array<double, 4>;

struct SceneObject {
  std::string name;  // "object_3"
  ObjectKind kind = ObjectKind::kBlock;
  std::string color;  // the protocol's colour name ("green")
  Rgba rgba{0.5, 0.5, 0.5, 1.0};
  // Blocks: the cube centre. Bowls: the protocol's reported pose (≈ dish centre, z = 0.03).
  // YCB objects: the frame at the mesh's volumetric centroid with the mesh axes (protocol §3.2).
  Pose pose;
};

// Static scenery that is not part of the belief (the packing square).
struct Fixture {
  std::string name;
  Pose pose;
  Vec3 half_extents = Vec3::Zero();
  Rgba rgba{0.6, 0.6, 0.6, 1.0};
  bool collides = true;
};

struct Scene {
  std::vector<SceneObject> objects;
  std::vector<Fixture> fixtures;
  // The geometry of the YCB objects: empty = the primitive compounds (ycb_objects.h); else
  // the real meshes under this dataset folder (<id>_<name>/google_16k/nontextured.ply), read
  // and decomposed once per process (ycb_shapes.h). Twin, scene generation, program API,
  // grasp sampler and goal checks all take their geometry from here.
  std::string ycb_mesh_dir;

  const SceneObject* Find(const std::string& name) const {
    for (const auto& o : objects) {
      if (o.name == name) return &o;
    }
    return nullptr;
  }
};

}  // namespace ifl::sim
