#include "ccsp/violation_mode.h"

#include <gtest/gtest.h>

namespace ifl::ccsp {
namespace {

ViolationMode Mode(std::int64_t count, std::int64_t first, std::string object) {
  ViolationMode m;
  m.kind = ModeKind::kViolation;
  m.step = 0;
  m.action = "pick";
  m.message = "[Twin] Collision detected between " + object + " object gripper finger";
  m.count = count;
  m.first_sample = first;
  return m;
}

TEST(ViolationModeTest, TextIsTheProtocolKey) {
  EXPECT_EQ(Mode(1, 0, "object_5").Text(),
            "Step 0, Action pick, Violation: [Twin] Collision detected between object_5 object "
            "gripper finger");
}

TEST(ViolationModeTest, FeedbackMatchesThePaper) {
  std::vector<ViolationMode> modes{Mode(250, 0, "object_5"), Mode(250, 3, "object_6"),
                                   Mode(10, 1, "object_7")};
  EXPECT_EQ(FeedbackText(modes, {}),
            "250 occurrences: Step 0, Action pick, Violation: [Twin] Collision detected between "
            "object_5 object gripper finger\n"
            "250 occurrences: Step 0, Action pick, Violation: [Twin] Collision detected between "
            "object_6 object gripper finger\n");
  FeedbackOptions proto;
  proto.protocol_spelling = true;
  proto.top_k = 1;
  EXPECT_EQ(FeedbackText(modes, proto),
            "250 occurences: Step 0, Action pick, Violation: [Twin] Collision detected between "
            "object_5 object gripper finger\n");
  EXPECT_EQ(FeedbackText({}, {}), "");
}

TEST(ViolationModeTest, RankingIsATotalOrder) {
  // more occurrences first, then the earlier first sample, then the text
  EXPECT_TRUE(RanksBefore(Mode(5, 9, "b"), Mode(4, 0, "a")));
  EXPECT_TRUE(RanksBefore(Mode(5, 1, "b"), Mode(5, 2, "a")));
  EXPECT_TRUE(RanksBefore(Mode(5, 1, "a"), Mode(5, 1, "b")));
  EXPECT_FALSE(RanksBefore(Mode(5, 1, "a"), Mode(5, 1, "a")));
}

TEST(ViolationModeTest, ProgramErrorsShowTheirTraceback) {
  ViolationMode m;
  m.kind = ModeKind::kProgramError;
  m.detail =
      "Traceback (most recent call last):\n  File \"<llm>\", line 3, in gen_plan\n"
      "ZeroDivisionError: division by zero\n";
  m.message = ErrorSummaryLine(m.detail);
  m.count = 3;
  m.first_sample = 4;
  EXPECT_EQ(m.message, "ZeroDivisionError: division by zero");
  EXPECT_EQ(FeedbackText({m}, {}),
            "3 occurrences: Program error: ZeroDivisionError: division by zero\n"
            "First occurrence (sample 4):\n" +
                m.detail);
}

TEST(ViolationModeTest, SummaryLineSkipsTrailingBlankLines) {
  EXPECT_EQ(ErrorSummaryLine("a\n  b  \n\n \n"), "b");
  EXPECT_EQ(ErrorSummaryLine("only"), "only");
  EXPECT_EQ(ErrorSummaryLine("\n\n"), "(empty error message)");
}

}  // namespace
}  // namespace ifl::ccsp
