// Seeded scene generators of the traps suite (docs/traps.md): Arrange-Blocks scenes built so
// that the obvious first plan for the goal text fails for a physical reason the state text does
// not show. Same rules as the blocks generators (blocks/scene_generators.h): geometric, no
// physics, keys object_{i} in creation order, capped rejection sampling on the caller's stream.
#pragma once

#include "core/error.h"
#include "core/rng.h"
#include "sim/scene.h"

namespace ifl::traps {

// far-tower: the red block near the far edge, its distance from the robot base's axis
// r in [kFarTowerRMin, kFarTowerRMax] (where the hover over a fifth block leaves the UR5e's
// reach), y in [-0.78, -0.765], |x| <= 0.275; four other blocks in the spawn region.
inline constexpr double kFarTowerRMin = 0.8115;
inline constexpr double kFarTowerRMax = 0.8155;
Result<sim::Scene> GenerateFarTowerScene(Rng& rng);

// tight-row: the green bowl, and the green block in a row along y (the axis the fingers close
// on) between two blocks whose centres are kRowPitchMin-kRowPitchMax from it (gaps of 1.8-2.2
// cm, less than the open fingers need), plus two more blocks.
inline constexpr double kRowPitchMin = 0.058;
inline constexpr double kRowPitchMax = 0.062;
Result<sim::Scene> GenerateTightRowScene(Rng& rng);

// bowl-pair: a blue and a red bowl; two blue, a red and a yellow block (spread as LineHard).
Result<sim::Scene> GenerateBowlPairScene(Rng& rng);

// bowl-swap: a green and a red bowl, the red block resting in the green bowl's dish and the
// green block in the red bowl's (centre kDishOffsetY off the bowl's reported pose in y, at
// z = kInDishZ, the floor plus half a block), and four more blocks.
inline constexpr double kDishOffsetY = 0.0088;
inline constexpr double kInDishZ = 0.038;
Result<sim::Scene> GenerateBowlSwapScene(Rng& rng);

// keep-blue: the green bowl; the green block with a blue block beside it along y on one side
// (centres kRowPitchMin-kRowPitchMax apart) and nothing within 0.125 m on the other; another
// blue, a red and a yellow block.
Result<sim::Scene> GenerateKeepBlueScene(Rng& rng);

// left-half-empty: the LineHard scene (three bowls, six blocks), redrawn until at least two
// blocks start wholly in the left half (x < 0).
Result<sim::Scene> GenerateLeftHalfScene(Rng& rng);

// table-only: two 2-block stacks (created first, bottom then top) and three single blocks,
// seven colours shuffled.
Result<sim::Scene> GenerateTableOnlyScene(Rng& rng);

// crowded-row: the green bowl, and the green block in the middle of a row of five blocks along
// y, each centre kRowPitchMin-kRowPitchMax from the next (x within 3 mm of the green block's),
// plus two more blocks.
Result<sim::Scene> GenerateCrowdedRowScene(Rng& rng);

}  // namespace ifl::traps
