#include "agents/thinking.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace ifl::agents {

namespace {
std::size_t FindTag(std::string_view text, std::string_view tag, std::size_t from) {
  auto it = std::search(text.begin() + std::ptrdiff_t(from), text.end(), tag.begin(), tag.end(),
                        [](char a, char b) {
                          return std::tolower(static_cast<unsigned char>(a)) ==
                                 std::tolower(static_cast<unsigned char>(b));
                        });
  return it == text.end() ? std::string_view::npos : std::size_t(it - text.begin());
}
}  // namespace

WithoutThinking StripThinking(std::string_view reply) {
  constexpr std::string_view kOpen = "<think>";
  constexpr std::string_view kClose = "</think>";
  WithoutThinking out;
  std::size_t removed = 0;
  int sections = 0;
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = FindTag(reply, kOpen, pos);
    const std::size_t close =
        open == std::string_view::npos ? open : FindTag(reply, kClose, open + kOpen.size());
    if (close == std::string_view::npos) {
      out.text.append(reply.substr(pos));
      break;
    }
    out.text.append(reply.substr(pos, open - pos));
    removed += close - open - kOpen.size();
    ++sections;
    pos = close + kClose.size();
  }
  if (sections > 0) {
    out.note = fmt::format("ignored the reply's <think> section{} ({} characters)",
                           sections == 1 ? "" : "s", removed);
  }
  return out;
}

}  // namespace ifl::agents
