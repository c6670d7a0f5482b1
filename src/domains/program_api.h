// What the program runtime needs from a domain: the Python API a plan program sees (the text
// the prompts include verbatim) and the initial state it is handed. Domain-agnostic; each
// domain builds one (blocks/program_api.h).
//
// Contract between an API file and the runtime (docs/program-runtime.md): the source defines
// `_ifl_initial(state)` turning `initial_state` (parsed JSON) into the object passed as
// gen_plan's first argument, and may define `_ifl_pose_from_host([x, y, z, r, p, y])` for pose
// parameters. Samplers describe themselves with `_ifl_describe()`; poses returned in actions
// provide `_ifl_pose()`.
#pragma once

#include <string>
#include <string_view>

#include "core/json.h"

namespace ifl::domains {

struct ProgramApi {
  std::string domain;         // "blocks", "drawing", "ycb"
  std::string python_source;  // the whole API: ProgramApiPrelude() followed by the domain file
  Json initial_state;         // what `_ifl_initial` receives
};

// The domain-independent part of every API (Action, ContinuousSampler, DiscreteSampler, np,
// math): src/domains/program_api.py, embedded at build time.
std::string_view ProgramApiPrelude();

}  // namespace ifl::domains
