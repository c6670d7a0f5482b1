// Checks of a user's scene before anything reaches the twin, each a located one-line error:
// no objects at all, non-finite numbers, objects off the table or under it, too many objects, interpenetrating objects (names
// and depth), floating objects (refused: the twin would let them fall before the first step);
// drawing: obstacles that leave the canvas. Unknown categories and colours and duplicate names
// are refused by the scene readers (scene_json.h, drawing/turtle_state.h).
#pragma once

#include <string_view>

#include "core/error.h"
#include "domains/drawing/turtle_state.h"
#include "sim/scene.h"

namespace ifl::domains {

inline constexpr int kMaxSceneObjects = 24;
// Two objects interpenetrate when their boxes overlap by more than this (m) on every axis.
inline constexpr double kPenetrationTolerance = 0.002;
// An object floats when its bottom is more than this (m) above the table and above every
// object under it.
inline constexpr double kFloatTolerance = 0.006;

// `where` prefixes each error ("task.toml:scene").
Status ValidateTabletopScene(const sim::Scene& scene, std::string_view where);
Status ValidateDrawingScene(const drawing::TurtleState& scene, std::string_view where);

}  // namespace ifl::domains
