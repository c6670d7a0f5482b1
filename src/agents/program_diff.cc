#include "agents/program_diff.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>

namespace ifl::agents {

namespace {

std::vector<std::string> Lines(std::string_view text) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) {
      if (pos < text.size()) out.emplace_back(text.substr(pos));
      break;
    }
    out.emplace_back(text.substr(pos, nl - pos));
    pos = nl + 1;
  }
  return out;
}

// "# Subgoal 3: ..." -> 3.
std::optional<int> MarkerNumber(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
  if (i >= line.size() || line[i] != '#') return std::nullopt;
  ++i;
  while (i < line.size() && line[i] == ' ') ++i;
  static constexpr std::string_view kWord = "subgoal";
  if (line.size() - i < kWord.size()) return std::nullopt;
  for (std::size_t k = 0; k < kWord.size(); ++k) {
    if (std::tolower(static_cast<unsigned char>(line[i + k])) != kWord[k]) return std::nullopt;
  }
  i += kWord.size();
  while (i < line.size() && line[i] == ' ') ++i;
  int value = 0;
  bool digits = false;
  while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) {
    value = value * 10 + (line[i] - '0');
    digits = true;
    ++i;
  }
  if (!digits) return std::nullopt;
  return value;
}

}  // namespace

std::map<int, std::vector<std::string>> SubgoalBlocks(std::string_view code) {
  std::map<int, std::vector<std::string>> blocks;
  int current = 0;
  blocks[0];
  for (std::string& line : Lines(code)) {
    if (auto k = MarkerNumber(line)) current = *k;
    blocks[current].push_back(std::move(line));
  }
  return blocks;
}

std::vector<int> SubgoalNumbers(std::string_view code) {
  std::set<int> ks;
  for (const std::string& line : Lines(code)) {
    if (auto k = MarkerNumber(line)) ks.insert(*k);
  }
  return {ks.begin(), ks.end()};
}

ProgramDiff DiffPrograms(std::string_view before, std::string_view after) {
  const std::vector<std::string> a = Lines(before);
  const std::vector<std::string> b = Lines(after);
  const std::size_t n = a.size(), m = b.size();
  // lcs[i][j] = LCS length of a[i..] and b[j..].
  std::vector<std::vector<int>> lcs(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t j = m; j-- > 0;) {
      lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    }
  }
  ProgramDiff diff;
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && a[i] == b[j]) {
      diff.unified += "  " + a[i] + "\n";
      ++i;
      ++j;
    } else if (j < m && (i == n || lcs[i][j + 1] >= lcs[i + 1][j])) {
      diff.unified += "+ " + b[j] + "\n";
      ++diff.lines_added;
      ++j;
    } else {
      diff.unified += "- " + a[i] + "\n";
      ++diff.lines_removed;
      ++i;
    }
  }
  const auto blocks_a = SubgoalBlocks(before);
  const auto blocks_b = SubgoalBlocks(after);
  std::set<int> keys;
  for (const auto& [k, v] : blocks_a) keys.insert(k);
  for (const auto& [k, v] : blocks_b) keys.insert(k);
  for (int k : keys) {
    auto ia = blocks_a.find(k);
    auto ib = blocks_b.find(k);
    const bool same = ia != blocks_a.end() && ib != blocks_b.end() && ia->second == ib->second;
    if (!same) diff.blocks_changed.push_back(k);
  }
  return diff;
}

Json ToJson(const ProgramDiff& d) {
  return {{"lines_added", d.lines_added},
          {"lines_removed", d.lines_removed},
          {"lines_changed", d.lines_changed()},
          {"blocks_changed", d.blocks_changed},
          {"unified", d.unified}};
}

}  // namespace ifl::agents
