// The plan-program API of Arrange-Blocks: src/domains/blocks/api.py (embedded at build time)
// and the initial state of a scene in the form that file turns into a RavenBelief.
#pragma once

#include <string_view>

#include "domains/program_api.h"
#include "sim/scene.h"

namespace ifl::blocks {

// The text of blocks/api.py alone (without the shared prelude).
std::string_view ProgramApiSource();

// {"objects": [{"name", "category", "color", "pose": [x, y, z, roll, pitch, yaw]}, ...]} in
// scene order, with exact (unrounded) poses.
Json ProgramInitialState(const sim::Scene& scene);

// The full descriptor: prelude + blocks/api.py, and the scene's initial state.
domains::ProgramApi MakeProgramApi(const sim::Scene& scene);

}  // namespace ifl::blocks
