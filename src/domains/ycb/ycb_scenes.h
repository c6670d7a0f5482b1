// Seeded scene generators of the Arrange-YCB tasks (protocol §3.3, with its bugs fixed: a
// capped rejection loop that returns an error instead of sys.exit, and a packing square drawn
// as wide as the goal). Objects rest at their measured resting heights on the table (z = 0),
// keys are object_{i} in creation order. docs/ycb.md states every rule.
#pragma once

#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "domains/ycb/ycb_geometry.h"
#include "sim/scene.h"

namespace ifl::ycb {

inline constexpr double kTableCenterX = 0.0;
inline constexpr double kTableCenterY = -0.5;
inline constexpr double kPackingHalf = 0.06;  // the goal: within 0.06 of the centre in x and y
inline constexpr const char* kPackingSquareName = "packing_square";
inline constexpr int kMaxRounds = 1000;   // whole-scene placement rounds (protocol)
inline constexpr double kOverhang = 0.4;  // AABB shrunk by 0.4 x the object's extent per side
inline constexpr double kSpawnClearance = 0.002;  // m between any two pieces' boxes

struct YcbSpec {
  sim::ObjectKind kind = sim::ObjectKind::kBanana;
  std::string color;
};

// A YCB object named object_{index} resting on the table at (x, y) with the given yaw, at the
// resting height of `shape` (default: the primitive compound's).
sim::SceneObject MakeYcbObject(int index, const YcbSpec& spec, double x, double y, double yaw,
                               const sim::YcbShape* shape = nullptr);

// Protocol §3.3: every round places every object (yaw ~ U(-pi, pi), its rotated box's centre
// uniform in `region` shrunk by 0.4 x the box's extent per side); a round is accepted when no
// two objects' piece boxes come within kSpawnClearance. Fails after kMaxRounds rounds. The
// objects' shapes come from `ycb_mesh_dir` (empty: the primitive compounds), which the scene
// keeps as its geometry source; an unreadable mesh is an error naming the file.
Result<sim::Scene> GenerateYcbScene(const std::vector<YcbSpec>& specs, const Aabb& region, Rng& rng,
                                    const std::string& ycb_mesh_dir = {});

// PackingYCB: yellow banana, red strawberry, red strawberry in 80 % of the table
// (x in [-0.24, 0.24], y in [-0.74, -0.26]), plus a visual-only grey square of the goal's
// size (0.12 m) at the table centre.
Result<sim::Scene> GeneratePackingYcbScene(Rng& rng, const std::string& ycb_mesh_dir = {});
// StackingYCB: red strawberry, blue potted meat can, red apple, green pear, orange power
// drill, yellow banana on the whole table.
Result<sim::Scene> GenerateStackingYcbScene(Rng& rng, const std::string& ycb_mesh_dir = {});

}  // namespace ifl::ycb
