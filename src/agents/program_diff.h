// What changed between two programs of an episode: a line diff (longest common subsequence),
// the number of lines added and removed, and which `# Subgoal k` blocks differ, so a repair
// can be checked against the blocks it was asked to change.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/json.h"

namespace ifl::agents {

// The program split at its `# Subgoal k` comments (case-insensitive, "# Subgoal 2:" or
// "# subgoal 2 -"): block 0 is everything before the first marker (imports, the def line),
// block k runs to the next marker. Lines after the last block's end stay in that block.
std::map<int, std::vector<std::string>> SubgoalBlocks(std::string_view code);
// The subgoal numbers k that have a marker, in ascending order.
std::vector<int> SubgoalNumbers(std::string_view code);

struct ProgramDiff {
  int lines_added = 0;
  int lines_removed = 0;
  int lines_changed() const { return lines_added + lines_removed; }
  std::string unified;              // "- old line" / "+ new line" / "  same line"
  std::vector<int> blocks_changed;  // subgoal numbers whose block text differs (0 = preamble)
};

ProgramDiff DiffPrograms(std::string_view before, std::string_view after);
Json ToJson(const ProgramDiff& diff);

}  // namespace ifl::agents
