// Finding the program in a model's reply: the one extraction rule of the code generator, the
// baselines' program writers and `solve --program`. As the PRoC3S protocol does, every
// ```python fenced block, in order, concatenated — with these departures, each noted:
// - ```py / ```python3 / ```py3 fences count as ```python;
// - without any, unlabelled ``` fences are used;
// - when two or more blocks define gen_plan (a first draft and a corrected version), the last
//   block that defines both gen_plan and gen_domain is used, with the earlier blocks that
//   define neither (helpers) in front of it;
// - a reply with no fence at all whose text defines gen_plan at the top level is taken whole
//   (a bare .py file).
#pragma once

#include <string>
#include <string_view>

#include "core/error.h"

namespace ifl::program {

// The largest program the runtime loads (and `solve --program` reads): 1 MiB.
inline constexpr std::size_t kMaxProgramBytes = std::size_t{1} << 20;

struct ExtractedCode {
  std::string code;
  int blocks = 0;           // fenced blocks used (0: the whole reply, unfenced)
  bool unlabelled = false;  // true when no ```python block existed and bare ``` fences were used
  int first_line = 0;       // reply line (1-based) of the first code line
  std::string note;         // human-readable remark ("used 1 unlabelled fenced block"), or empty
};

// Code of all ```python blocks. A block runs from the line after the opening fence (the rest
// of the tag line is dropped) to the next ```; blocks are joined with one newline so line N of
// the first block is line N of the code. An unterminated last block runs to the end of the
// reply. Fails with kParse when the reply holds no fenced block and defines no gen_plan.
Result<ExtractedCode> ExtractProgramCode(std::string_view reply);

}  // namespace ifl::program
