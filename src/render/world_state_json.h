// The tabletop final state an episode record keeps (check.execution.final_state, written by
// the blocks/YCB instance): {"objects": [{"name", "pose": [x, y, z, roll, pitch, yaw]}],
// "held": name or null}, read back for pictures.
#pragma once

#include <string_view>

#include "core/error.h"
#include "core/json.h"
#include "sim/twin.h"

namespace ifl::render {

// `where` locates errors ("run.json#/rounds/2/check/execution/final_state").
Result<sim::WorldState> WorldStateFromJson(const Json& j, std::string_view where);

}  // namespace ifl::render
