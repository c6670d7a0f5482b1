// The Arrange-Blocks tasks as registry entries: the paper's four (pyramid, line, packing,
// unstack) and the hard suite of issue 11 (unstack-deep, pyramid-6, tower-4, packing-tight,
// line-cluttered, reach-corner).
#pragma once

#include <vector>

#include "domains/task.h"

namespace ifl::blocks {

std::vector<domains::Task> BlocksTasks();

}  // namespace ifl::blocks
