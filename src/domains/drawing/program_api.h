// The plan-program API of the Draw domain: src/domains/drawing/api.py (embedded at build time)
// and the initial state of a scene in the form that file turns into a TurtleState.
#pragma once

#include <string_view>

#include "domains/drawing/turtle_state.h"
#include "domains/program_api.h"

namespace ifl::drawing {

// The text of drawing/api.py alone (without the shared prelude).
std::string_view ProgramApiSource();

// The full descriptor: prelude + drawing/api.py, and ToJson(state) (obstacles with exact
// values, drawn lines) as the initial state.
domains::ProgramApi MakeProgramApi(const TurtleState& state);

}  // namespace ifl::drawing
