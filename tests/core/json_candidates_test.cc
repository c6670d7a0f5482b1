// FindJsonCandidates: fence bodies first (an unterminated fence runs to the end), then
// balanced spans of the whole text, strings respected, mismatched brackets skipped.
#include "core/json_candidates.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ifl {
namespace {

std::vector<std::string> Texts(std::string_view text, JsonCandidateOptions options = {}) {
  std::vector<std::string> out;
  for (const auto& c : FindJsonCandidates(text, options)) out.emplace_back(c.text);
  return out;
}

TEST(JsonCandidates, FenceBodiesComeFirstThenSpans) {
  const std::string text = "Here {\"a\": 1}\n```json\n{\"b\": 2}\n```\nand [1, 2]";
  EXPECT_EQ(Texts(text), (std::vector<std::string>{"{\"b\": 2}\n", "{\"a\": 1}", "{\"b\": 2}",
                                                   "[1, 2]"}));
  EXPECT_EQ(Texts(text, {.arrays = false}),
            (std::vector<std::string>{"{\"b\": 2}\n", "{\"a\": 1}", "{\"b\": 2}"}));
}

TEST(JsonCandidates, OffsetsPointIntoTheText) {
  const std::string text = "xx {\"k\": \"v\"} yy";
  const auto c = FindJsonCandidates(text);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].offset, 3u);
  EXPECT_FALSE(c[0].fenced);
  EXPECT_EQ(text.substr(c[0].offset, c[0].text.size()), c[0].text);
}

TEST(JsonCandidates, UnterminatedFenceRunsToTheEnd) {
  const auto c = FindJsonCandidates("```json\n{\"nodes\": []}\n");
  ASSERT_FALSE(c.empty());
  EXPECT_TRUE(c[0].fenced);
  EXPECT_EQ(c[0].text, "{\"nodes\": []}\n");
}

TEST(JsonCandidates, BracesInsideStringsAndEscapesAreIgnored) {
  EXPECT_EQ(Texts(R"(say {"t": "a } \" { b"} done)"),
            (std::vector<std::string>{R"({"t": "a } \" { b"})"}));
}

TEST(JsonCandidates, OutermostSpanOnlyAndMismatchSkipped) {
  EXPECT_EQ(Texts(R"({"a": {"b": [1]}} then {"c": [2}})"),
            (std::vector<std::string>{R"({"a": {"b": [1]}})"}));
  EXPECT_EQ(BalancedJsonEnd("{[}]", 0), std::string_view::npos);
  EXPECT_EQ(BalancedJsonEnd("{\"x\": 1", 0), std::string_view::npos);
  EXPECT_EQ(BalancedJsonEnd("[{}] tail", 0), 4u);
}

}  // namespace
}  // namespace ifl
