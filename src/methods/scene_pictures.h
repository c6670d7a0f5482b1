// Pictures of a tabletop scene for a model to look at (render/scene_renderer.h): the VLM goal
// check's before/after renders and --vision's initial-scene pictures, PNG in base64.
#pragma once

#include <span>
#include <vector>

#include "core/error.h"
#include "llm/message.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace ifl::methods {

// The size of every picture a model receives (one 512-pixel tile of the OpenAI vision models).
inline constexpr int kPictureWidth = 512;
inline constexpr int kPictureHeight = 384;

// For each state in order, its front then its top picture of `scene`.
Result<std::vector<llm::Image>> ScenePictures(const sim::Scene& scene,
                                              std::span<const sim::WorldState> states);

}  // namespace ifl::methods
