// The Arrange-Blocks tasks as registry entries: the paper's four (pyramid, line, packing,
// unstack) and the hard suite of issue 11 (unstack-deep, pyramid-6, tower-4, packing-tight,
// line-cluttered, reach-corner).
#pragma once

#include <vector>

#include "core/action.h"
#include "core/error.h"
#include "domains/task.h"

namespace ifl::blocks {

std::vector<domains::Task> BlocksTasks();

// The blocks skills are pick([x, y, z]) and place([x, y, z]): exactly three numbers each.
// Errors are located as "<where>[i]".
Status ValidateBlocksPlan(const Plan& plan, std::string_view where);

}  // namespace ifl::blocks
