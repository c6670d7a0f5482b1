#include "program/code_extraction.h"

#include <algorithm>
#include <vector>

#include "core/json.h"

namespace ifl::program {

namespace {

struct Block {
  std::size_t begin;  // first byte of the code
  std::size_t end;    // one past the last byte
};

// Fenced blocks whose opening fence is "```" + tag (tag "python"), or bare fences when `bare`
// (``` followed by optional spaces and a newline).
std::vector<Block> FindBlocks(std::string_view text, bool bare) {
  std::vector<Block> out;
  std::size_t pos = 0;
  while ((pos = text.find("```", pos)) != std::string_view::npos) {
    std::size_t after = pos + 3;
    const std::size_t eol = std::min(text.find('\n', after), text.size());
    const std::string_view tag = text.substr(after, eol - after);
    bool match;
    if (bare) {
      match = tag.find_first_not_of(" \t\r") == std::string_view::npos;
    } else {
      match = tag.starts_with("python");
    }
    const std::size_t code_begin = std::min(eol + 1, text.size());
    std::size_t close = text.find("```", code_begin);
    if (!match) {
      // Skip this whole fenced block so that its closing fence is not taken for an opening one.
      pos = close == std::string_view::npos ? text.size() : close + 3;
      continue;
    }
    const std::size_t code_end = close == std::string_view::npos ? text.size() : close;
    out.push_back({code_begin, code_end});
    pos = close == std::string_view::npos ? text.size() : close + 3;
  }
  return out;
}

}  // namespace

Result<ExtractedCode> ExtractProgramCode(std::string_view reply) {
  ExtractedCode out;
  std::vector<Block> blocks = FindBlocks(reply, /*bare=*/false);
  if (blocks.empty()) {
    blocks = FindBlocks(reply, /*bare=*/true);
    out.unlabelled = !blocks.empty();
  }
  if (blocks.empty()) {
    return MakeError(ErrorCode::kParse,
                     "the reply contains no ```python code block with gen_plan and gen_domain",
                     "reply");
  }
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (i > 0) out.code += '\n';
    out.code.append(reply.substr(blocks[i].begin, blocks[i].end - blocks[i].begin));
  }
  out.blocks = static_cast<int>(blocks.size());
  out.first_line = LineColumn(reply, blocks.front().begin).first;
  if (out.unlabelled) {
    out.note = "no ```python block; used " + std::to_string(out.blocks) +
               " unlabelled fenced block" + (out.blocks == 1 ? "" : "s");
  }
  return out;
}

}  // namespace ifl::program
