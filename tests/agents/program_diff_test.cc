// Program diffs: line counts from the LCS, and which `# Subgoal k` blocks changed.
#include "agents/program_diff.h"

#include <gtest/gtest.h>

namespace ifl::agents {
namespace {

constexpr const char* kBefore =
    "def gen_plan(initial, x):\n"
    "    plan = []\n"
    "    # Subgoal 1: pick a\n"
    "    plan.append(Action(\"pick\", [0, 0, 0]))\n"
    "    # Subgoal 2: place a\n"
    "    plan.append(Action(\"place\", [x, 0, 0]))\n"
    "    return plan\n";

TEST(ProgramDiff, IdenticalProgramsHaveNoChanges) {
  const ProgramDiff d = DiffPrograms(kBefore, kBefore);
  EXPECT_EQ(d.lines_changed(), 0);
  EXPECT_TRUE(d.blocks_changed.empty());
}

TEST(ProgramDiff, OneChangedLineInOneBlock) {
  std::string after = kBefore;
  after.replace(after.find("[x, 0, 0]"), 9, "[x, 0.1, 0]");
  const ProgramDiff d = DiffPrograms(kBefore, after);
  EXPECT_EQ(d.lines_added, 1);
  EXPECT_EQ(d.lines_removed, 1);
  EXPECT_EQ(d.blocks_changed, (std::vector<int>{2}));
  EXPECT_NE(d.unified.find("- "
                           "    plan.append(Action(\"place\", [x, 0, 0]))"),
            std::string::npos);
  EXPECT_NE(d.unified.find("+ "
                           "    plan.append(Action(\"place\", [x, 0.1, 0]))"),
            std::string::npos);
}

TEST(ProgramDiff, InsertedBlockAndMarkers) {
  std::string after = kBefore;
  after.insert(after.find("    return"), "    # subgoal 3 - extra\n    pass\n");
  const ProgramDiff d = DiffPrograms(kBefore, after);
  EXPECT_EQ(d.lines_added, 2);
  EXPECT_EQ(d.lines_removed, 0);
  // "return plan" moved from block 2 to block 3: both differ.
  EXPECT_EQ(d.blocks_changed, (std::vector<int>{2, 3}));
  EXPECT_EQ(SubgoalNumbers(after), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(SubgoalBlocks(after).at(0).size(), 2u);  // def + plan = []
}

}  // namespace
}  // namespace ifl::agents
