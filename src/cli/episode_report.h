// The HTML report of an episode record (report/episode_html.h) with pictures of the scene and
// of each round's executed final state (render/), written beside the record by `run` and
// `demo` and by `report episode`.
#pragma once

#include <filesystem>

#include "core/error.h"
#include "core/json.h"
#include "render/canvas.h"

namespace ifl::cli {

// The drawing canvas of a TurtleState JSON (a drawing scene, an executed final state) with
// its obstacles' colours, for render/canvas.h.
Result<render::Canvas> CanvasFromJson(const Json& turtle_state, std::string_view where);

// `record_path` with the extension .html: runs/x.json -> runs/x.html.
std::filesystem::path ReportPathFor(const std::filesystem::path& record_path);

// Writes the report of `record` to `html` (atomically). `where` names the record in errors.
// Without `pictures` the scene is not rendered (a note says so).
Status WriteEpisodeReport(const Json& record, const std::filesystem::path& html,
                          const std::string& where, bool pictures = true);

}  // namespace ifl::cli
