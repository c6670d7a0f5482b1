// JSON form of a sim::Scene, for `instructflow scene --json` and `--scene FILE`:
//   {"objects": [{"name": "object_0", "category": "block", "color": "red",
//                 "rgba": [r, g, b, a], "pose": [x, y, z, roll, pitch, yaw]}, ...],
//    "fixtures": [{"name": "packing_square", "pose": [...], "half_extents": [hx, hy, hz],
//                  "rgba": [...], "collides": true}]}
// Loading validates every field and reports the file, line/column or JSON path of a problem.
#pragma once

#include <filesystem>
#include <string_view>

#include "core/error.h"
#include "core/json.h"
#include "sim/scene.h"

namespace ifl::domains {

OrderedJson SceneToJson(const sim::Scene& scene);

// `source` names the input in errors ("scene.json"). "rgba" may be omitted for a protocol
// colour; object names must be unique.
Result<sim::Scene> SceneFromJson(const Json& j, std::string_view source);

Result<sim::Scene> LoadSceneFile(const std::filesystem::path& path);

}  // namespace ifl::domains
