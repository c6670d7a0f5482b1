// Seeded scene generators of the Arrange-Blocks tasks (protocol §2.10, with its bugs fixed:
// capped rejection loops, xy spacing, `object_{i}` keys in creation order, and an Unstack
// target that is always buried). Scenes are built geometrically, no physics: blocks rest at
// z = 0.02 (0.06, 0.10, 0.14 when stacked), bowls at the protocol's reported z = 0.03, every
// orientation is the identity. docs/blocks-tasks.md states every rule.
#pragma once

#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "sim/scene.h"

namespace ifl::blocks {

// Spawn region and spacing of the protocol's samplers (metres).
inline constexpr double kSpawnXMin = -0.2;
inline constexpr double kSpawnXMax = 0.2;
inline constexpr double kSpawnYMin = -0.7;
inline constexpr double kSpawnYMax = -0.3;
inline constexpr double kSpreadSpacing = 0.125;  // fixed_objects_random_location
inline constexpr double kStackSpacing = 0.15;    // get_random_position (stack generator)
inline constexpr double kTableCenterX = 0.0;
inline constexpr double kTableCenterY = -0.5;
// Resting heights of a block centre and the reported bowl height.
inline constexpr double kBlockRestZ = sim::kTableTopZ + sim::kBlockSize / 2;  // 0.02
inline constexpr double kBowlZ = 0.03;
// The packing square: half extents 0.08 x 0.08 x 0.0015 centred at the table centre, z = 0.
inline constexpr double kPackingSquareHalf = 0.08;
inline constexpr double kTightSquareHalf = 0.07;  // packing-tight
inline constexpr double kSquareHalfHeight = 0.0015;
inline constexpr const char* kPackingSquareName = "packing_square";
// Rejection-sampling caps: draws per object, then whole-scene restarts on the same stream.
inline constexpr int kMaxDrawsPerObject = 1000;
inline constexpr int kMaxSceneAttempts = 20;

struct ObjectSpec {
  std::string color;
  sim::ObjectKind kind = sim::ObjectKind::kBlock;
};

// A block or bowl named object_{index} at (x, y, z) with identity orientation.
sim::SceneObject MakeObject(int index, const ObjectSpec& spec, double x, double y, double z);

// The protocol's random-location sampler: each object in order at x ~ U(-0.2, 0.2),
// y ~ U(-0.7, -0.3), accepted when farther than `spacing` (xy) from every earlier one.
Result<sim::Scene> GenerateSpreadScene(const std::vector<ObjectSpec>& specs, double spacing,
                                       Rng& rng);

// Pyramid and Line (LineHard): green, blue, red bowl; yellow, green, blue, red, green, blue
// block.
Result<sim::Scene> GenerateLineHardScene(Rng& rng);
// Packing: 5 red blocks and the 0.16 m grey square at the table centre (a fixture). A block
// whose footprint overlaps the square rests on it (z = 0.0215).
Result<sim::Scene> GeneratePackingScene(Rng& rng);
// Unstack: yellow, blue, pink, orange, brown, teal blocks and a green bowl, shuffled, blocks
// stacked at most 3 high; one block with another on top of it is recoloured green.
Result<sim::Scene> GenerateUnstackScene(Rng& rng);

// The hard suite (issue 11).
// unstack-deep: the green block under 3 others, two more 2-block stacks, green/blue/red bowls.
Result<sim::Scene> GenerateUnstackDeepScene(Rng& rng);
// tower-4: red, blue, yellow, green blocks spread out with one on top of another, plus a blue
// and a red bowl.
Result<sim::Scene> GenerateTower4Scene(Rng& rng);
// packing-tight: nine blocks (every protocol colour) outside the 0.14 m centre square.
Result<sim::Scene> GeneratePackingTightScene(Rng& rng);
// line-cluttered: one bowl on y = -0.5, two bowls beside it, two of six blocks on the line.
Result<sim::Scene> GenerateLineClutteredScene(Rng& rng);
// reach-corner: three bowls and four blocks, the green one on the right half (x > 0.05).
Result<sim::Scene> GenerateReachCornerScene(Rng& rng);

// The square fixture of a packing scene (nullptr if the scene has none).
const sim::Fixture* FindPackingSquare(const sim::Scene& scene);

}  // namespace ifl::blocks
