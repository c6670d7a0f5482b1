// The plan-program API of Arrange-YCB: src/domains/ycb/api.py (embedded at build time) and the
// initial state of a scene in the form that file turns into a RavenBelief of RavenObjects
// with their sizes.
#pragma once

#include <string_view>

#include "domains/program_api.h"
#include "sim/scene.h"

namespace ifl::ycb {

// The text of ycb/api.py alone (without the shared prelude).
std::string_view ProgramApiSource();

// {"objects": [{"name", "category", "color", "pose": [x, y, z, roll, pitch, yaw], "extent":
// [x, y, z], "bottom_offset", "top_offset"}, ...]} in scene order, with exact (unrounded)
// poses. Sizes are those of the object table (sim/ycb_objects.h); a block (not used by the
// YCB tasks) is a 4 cm cube.
Json ProgramInitialState(const sim::Scene& scene);

// The full descriptor: prelude + ycb/api.py, and the scene's initial state.
domains::ProgramApi MakeProgramApi(const sim::Scene& scene);

}  // namespace ifl::ycb
