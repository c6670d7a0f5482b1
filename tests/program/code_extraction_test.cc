#include "program/code_extraction.h"

#include <gtest/gtest.h>

namespace ifl::program {
namespace {

TEST(CodeExtraction, ConcatenatesAllPythonBlocksInOrder) {
  const std::string reply =
      "Here is the plan.\n```python\ndef gen_plan(initial):\n    return []\n```\n"
      "And the domain:\n```python\ndef gen_domain(initial):\n    return {}\n```\nDone.";
  auto code = ExtractProgramCode(reply);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(code->blocks, 2);
  EXPECT_FALSE(code->unlabelled);
  EXPECT_EQ(code->code,
            "def gen_plan(initial):\n    return []\n\ndef gen_domain(initial):\n    return {}\n");
  EXPECT_EQ(code->first_line, 3);
  EXPECT_TRUE(code->note.empty());
}

TEST(CodeExtraction, IgnoresOtherLanguagesAndUsesBareFencesOnlyWithoutPython) {
  const std::string mixed = "```json\n{\"a\": 1}\n```\n```python\nx = 1\n```\n```\ny = 2\n```";
  auto code = ExtractProgramCode(mixed);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(code->code, "x = 1\n");

  auto bare = ExtractProgramCode("text\n```\ny = 2\n```\n");
  ASSERT_TRUE(bare.has_value());
  EXPECT_TRUE(bare->unlabelled);
  EXPECT_EQ(bare->code, "y = 2\n");
  EXPECT_NE(bare->note.find("unlabelled"), std::string::npos);

  // ```py is not ```python, and is not a bare fence either (as in the protocol).
  EXPECT_FALSE(ExtractProgramCode("```py\nz = 3\n```").has_value());
}

TEST(CodeExtraction, NoFenceIsAParseErrorAndAnUnterminatedBlockRunsToTheEnd) {
  auto none = ExtractProgramCode("def gen_plan(initial): return []");
  ASSERT_FALSE(none.has_value());
  EXPECT_EQ(none.error().code, ErrorCode::kParse);

  auto open = ExtractProgramCode("```python\nx = 1\ny = 2");
  ASSERT_TRUE(open.has_value());
  EXPECT_EQ(open->code, "x = 1\ny = 2");
}

}  // namespace
}  // namespace ifl::program
