#include "program/code_extraction.h"

#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <vector>

#include "core/json.h"

namespace ifl::program {

namespace {

struct Block {
  std::size_t begin;  // first byte of the code
  std::size_t end;    // one past the last byte
  std::string tag;    // the fence's language tag ("python", "py", or "" for a bare fence)
};

// The first word of a fence's tag line.
std::string_view TagWord(std::string_view tag) {
  const std::size_t b = tag.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  tag.remove_prefix(b);
  return tag.substr(0, tag.find_first_of(" \t\r{"));
}

bool IsPythonTag(std::string_view word) {
  return word == "python" || word == "python3" || word == "py" || word == "py3";
}

// Fenced blocks whose opening fence is "```" + a Python tag, or bare fences when `bare`
// (``` followed by optional spaces and a newline).
std::vector<Block> FindBlocks(std::string_view text, bool bare) {
  std::vector<Block> out;
  std::size_t pos = 0;
  while ((pos = text.find("```", pos)) != std::string_view::npos) {
    std::size_t after = pos + 3;
    const std::size_t eol = std::min(text.find('\n', after), text.size());
    const std::string_view word = TagWord(text.substr(after, eol - after));
    const bool match = bare ? word.empty() : IsPythonTag(word);
    const std::size_t code_begin = std::min(eol + 1, text.size());
    std::size_t close = text.find("```", code_begin);
    if (!match) {
      // Skip this whole fenced block so that its closing fence is not taken for an opening one.
      pos = close == std::string_view::npos ? text.size() : close + 3;
      continue;
    }
    const std::size_t code_end = close == std::string_view::npos ? text.size() : close;
    out.push_back({code_begin, code_end, std::string(word)});
    pos = close == std::string_view::npos ? text.size() : close + 3;
  }
  return out;
}

bool DefinesAtTopLevel(std::string_view code, std::string_view function) {
  const std::regex re(fmt::format(R"((^|\n)def\s+{}\s*\()", function));
  return std::regex_search(code.begin(), code.end(), re);
}

std::string_view Text(std::string_view reply, const Block& b) {
  return reply.substr(b.begin, b.end - b.begin);
}

// With two or more blocks defining gen_plan: the last block that defines both functions,
// preceded by the blocks that define neither; all blocks unless the last gen_plan is complete.
std::vector<Block> LastCompleteVersion(std::string_view reply, const std::vector<Block>& blocks,
                                       std::string& note) {
  int plans = 0;
  int last_plan = -1;
  int last_complete = -1;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const std::string_view code = Text(reply, blocks[i]);
    const bool plan = DefinesAtTopLevel(code, "gen_plan");
    if (plan) {
      ++plans;
      last_plan = int(i);
    }
    if (plan && DefinesAtTopLevel(code, "gen_domain")) last_complete = int(i);
  }
  // A last gen_plan without its gen_domain corrects only gen_plan: joined, the later wins.
  if (plans < 2 || last_complete < 0 || last_complete != last_plan) return blocks;
  std::vector<Block> out;
  for (int i = 0; i < last_complete; ++i) {
    const std::string_view code = Text(reply, blocks[std::size_t(i)]);
    if (!DefinesAtTopLevel(code, "gen_plan") && !DefinesAtTopLevel(code, "gen_domain")) {
      out.push_back(blocks[std::size_t(i)]);
    }
  }
  out.push_back(blocks[std::size_t(last_complete)]);
  note = fmt::format(
      "the reply has {} code blocks defining gen_plan; used only the last complete version (the "
      "block at reply line {}){}",
      plans, LineColumn(reply, blocks[std::size_t(last_complete)].begin).first,
      out.size() > 1
          ? fmt::format(" after {} helper block{}", out.size() - 1, out.size() == 2 ? "" : "s")
          : "");
  return out;
}

void AddNote(std::string& note, std::string_view more) {
  if (more.empty()) return;
  if (!note.empty()) note += "; ";
  note += more;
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
    if (reply.find("```") == std::string_view::npos && DefinesAtTopLevel(reply, "gen_plan")) {
      out.code = std::string(reply);
      out.first_line = 1;
      out.note = "no fenced code block; the whole reply was taken as Python code";
      return out;
    }
    return MakeError(ErrorCode::kParse,
                     "the reply contains no ```python code block with gen_plan and gen_domain",
                     "reply");
  }
  if (out.unlabelled) {
    out.note = "no ```python block; used " + std::to_string(blocks.size()) +
               " unlabelled fenced block" + (blocks.size() == 1 ? "" : "s");
  } else {
    std::vector<std::string> tags;
    for (const Block& b : blocks) {
      if (b.tag != "python" && std::find(tags.begin(), tags.end(), b.tag) == tags.end()) {
        tags.push_back(b.tag);
      }
    }
    for (const std::string& t : tags)
      AddNote(out.note, fmt::format("used a ```{} block as ```python", t));
  }
  std::string version_note;
  blocks = LastCompleteVersion(reply, blocks, version_note);
  AddNote(out.note, version_note);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (i > 0) out.code += '\n';
    out.code.append(Text(reply, blocks[i]));
  }
  out.blocks = static_cast<int>(blocks.size());
  out.first_line = LineColumn(reply, blocks.front().begin).first;
  return out;
}

}  // namespace ifl::program
