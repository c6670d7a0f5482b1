// The drawing twin every command uses: the embodied (UR5e holding the pen) twin of the
// paper's runs by default, the planar one with --planar. `run`, `demo`, `bench`, `solve` and
// `check` share this option, its help text and the line that names the twin in use.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "domains/task_instance.h"

namespace ifl::cli {

inline constexpr const char* kPlanarHelp =
    "drawing: check plans in the planar twin instead of the default, the embodied (UR5e "
    "holding the pen) twin of the paper's runs";

// Adds --planar to `command`.
void AddPlanarFlag(CLI::App& command, bool& planar);
// `options` with the drawing twin chosen by `planar`.
domains::InstanceOptions WithTwin(domains::InstanceOptions options, bool planar);
// "Drawing twin: embodied (UR5e holding the pen)" or "Drawing twin: planar (--planar)" for a
// drawing task; empty for the other domains (which have one twin).
std::string TwinLine(const domains::TaskInfo& info, bool planar);
// "YCB geometry: primitive compounds" or "YCB geometry: meshes under DIR (banana 8 pieces,
// volume ratio 0.998; ...)" for an instance with YCB objects (--ycb-dir); empty otherwise.
std::string GeometryLine(const domains::TaskInstance& instance);

}  // namespace ifl::cli
