#include "core/json_candidates.h"

#include <string>

namespace ifl {

std::size_t BalancedJsonEnd(std::string_view text, std::size_t start) {
  std::string stack;
  bool in_string = false;
  for (std::size_t i = start; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      stack.push_back(c == '{' ? '}' : ']');
    } else if (c == '}' || c == ']') {
      if (stack.empty() || stack.back() != c) return std::string_view::npos;
      stack.pop_back();
      if (stack.empty()) return i + 1;
    }
  }
  return std::string_view::npos;
}

std::vector<JsonCandidate> FindJsonCandidates(std::string_view text,
                                              JsonCandidateOptions options) {
  std::vector<JsonCandidate> out;
  for (std::size_t pos = 0; (pos = text.find("```", pos)) != std::string_view::npos;) {
    std::size_t body = text.find('\n', pos + 3);
    if (body == std::string_view::npos) break;
    ++body;
    const std::size_t close = text.find("```", body);
    const std::size_t end = close == std::string_view::npos ? text.size() : close;
    out.push_back({body, text.substr(body, end - body), true});
    if (close == std::string_view::npos) break;
    pos = close + 3;
  }
  const std::size_t fences = out.size();
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c != '{' && !(options.arrays && c == '[')) continue;
    const std::size_t end = BalancedJsonEnd(text, i);
    if (end == std::string_view::npos) continue;
    const std::string_view span = text.substr(i, end - i);
    bool repeated = false;
    for (std::size_t k = 0; k < fences && !repeated; ++k) {
      repeated = out[k].offset == i && out[k].text == span;
    }
    if (!repeated) out.push_back({i, span, false});
    i = end - 1;
  }
  return out;
}

}  // namespace ifl
