// The traps suite (issue 21, docs/traps.md): Arrange-Blocks tasks whose obvious first plan fails
// for a physical reason the state text does not show (reach at height, finger clearance, the
// bowl's floor), and goals with a natural-language side constraint that their check enforces.
// Suite "traps", domain "blocks"; the blocks skills, program API and twin.
#pragma once

#include <vector>

#include "domains/task.h"

namespace ifl::traps {

std::vector<domains::Task> TrapsTasks();

}  // namespace ifl::traps
