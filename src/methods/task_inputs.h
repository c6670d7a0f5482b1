// What every agent of an episode is told about its task instance: the goal, the observed
// state text, the tabletop scene for exact reasoning (null for drawing) and the shared system
// message with the domain's program API.
#pragma once

#include "agents/planner.h"
#include "core/error.h"
#include "domains/program_api.h"
#include "domains/task_instance.h"

namespace ifl::methods {

// `api` is instance.MakeProgramApi(). Errors: the domain has no skill prompt. With `vision`
// (--vision), scene_pictures holds the front and top pictures of the observed scene (what the
// agents see, pose noise included); an instance without a tabletop scene (drawing) is an
// error then.
Result<agents::TaskInputs> MakeTaskInputs(const domains::TaskInstance& instance,
                                          const domains::ProgramApi& api, bool vision = false);

}  // namespace ifl::methods
