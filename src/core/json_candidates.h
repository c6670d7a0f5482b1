// Finding the JSON a model wrote inside free text: the bodies of ``` fences (an unterminated
// fence runs to the end of the text), then every balanced {...} (and, optionally, [...]) span
// of the whole text, strings and escapes respected. Shared by the readers of graph and
// constraint replies, which then try to parse each candidate in order.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace ifl {

struct JsonCandidate {
  std::size_t offset = 0;  // of `text` in the scanned text (for located diagnostics)
  std::string_view text;
  bool fenced = false;  // the body of a ``` fence
};

struct JsonCandidateOptions {
  bool arrays = true;  // also balanced [...] spans (not only {...})
};

// Fence bodies first, in order; then balanced spans in order of their start, outermost only
// (scanning resumes after a span). A span equal to a fence body is not repeated.
std::vector<JsonCandidate> FindJsonCandidates(std::string_view text,
                                              JsonCandidateOptions options = {});

// The end (one past the closing bracket) of the balanced span opening at text[start] ('{' or
// '['), or npos when it is not closed or the brackets do not match.
std::size_t BalancedJsonEnd(std::string_view text, std::size_t start);

}  // namespace ifl
