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

  // ```py (and ```python3) count as ```python, with a note.
  auto py = ExtractProgramCode("```py\nz = 3\n```");
  ASSERT_TRUE(py.has_value());
  EXPECT_EQ(py->code, "z = 3\n");
  EXPECT_EQ(py->note, "used a ```py block as ```python");
  EXPECT_FALSE(ExtractProgramCode("```pyth\nz = 3\n```").has_value());
}

TEST(CodeExtraction, UnfencedCodeIsTakenWholeOnlyWhenItDefinesGenPlan) {
  const std::string bare = "import math\ndef gen_plan(initial): return []\n";
  auto whole = ExtractProgramCode(bare);
  ASSERT_TRUE(whole.has_value());
  EXPECT_EQ(whole->code, bare);
  EXPECT_EQ(whole->blocks, 0);
  EXPECT_EQ(whole->first_line, 1);
  EXPECT_NE(whole->note.find("whole reply"), std::string::npos);

  auto none = ExtractProgramCode("I would pick the green block, then gen_plan(initial).");
  ASSERT_FALSE(none.has_value());
  EXPECT_EQ(none.error().code, ErrorCode::kParse);

  auto open = ExtractProgramCode("```python\nx = 1\ny = 2");
  ASSERT_TRUE(open.has_value());
  EXPECT_EQ(open->code, "x = 1\ny = 2");
}

TEST(CodeExtraction, OfADraftAndACorrectedVersionTheLastCompleteOneIsUsed) {
  const std::string reply =
      "Helpers:\n```python\nimport math\n```\nFirst try:\n```python\n"
      "def gen_plan(initial, x):\n    return [Action('pick', [x])]\n"
      "def gen_domain(initial):\n    return {'x': ContinuousSampler(0, 1)}\n```\n"
      "Wait, that is wrong. Corrected:\n```python\n"
      "def gen_plan(initial, y):\n    return [Action('pick', [y])]\n"
      "def gen_domain(initial):\n    return {'y': ContinuousSampler(0, 2)}\n```\n";
  auto code = ExtractProgramCode(reply);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(code->blocks, 2);
  EXPECT_EQ(code->code,
            "import math\n\ndef gen_plan(initial, y):\n    return [Action('pick', [y])]\n"
            "def gen_domain(initial):\n    return {'y': ContinuousSampler(0, 2)}\n");
  EXPECT_EQ(code->note,
            "the reply has 2 code blocks defining gen_plan; used only the last complete version "
            "(the block at reply line 14) after 1 helper block");

  // A later gen_plan alone (no gen_domain) is no complete version: all blocks, as before.
  const std::string partial =
      "```python\ndef gen_plan(initial):\n    return []\ndef gen_domain(initial):\n"
      "    return {}\n```\n```python\ndef gen_plan(initial):\n    return [Action('x', [])]\n```\n";
  auto joined = ExtractProgramCode(partial);
  ASSERT_TRUE(joined.has_value());
  EXPECT_EQ(joined->blocks, 2);
  EXPECT_TRUE(joined->note.empty());
}

}  // namespace
}  // namespace ifl::program
