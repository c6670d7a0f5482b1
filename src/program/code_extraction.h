// Finding the program in a model's reply, as the PRoC3S protocol does: every ```python fenced
// block, in order, concatenated. Without any, unlabelled ``` fences are accepted (and noted).
#pragma once

#include <string>
#include <string_view>

#include "core/error.h"

namespace ifl::program {

struct ExtractedCode {
  std::string code;
  int blocks = 0;           // fenced blocks used
  bool unlabelled = false;  // true when no ```python block existed and bare ``` fences were used
  int first_line = 0;       // reply line (1-based) of the first code line
  std::string note;         // human-readable remark ("used 1 unlabelled fenced block"), or empty
};

// Code of all ```python blocks. A block runs from the line after the opening fence (the rest
// of the tag line is dropped) to the next ```; blocks are joined with one newline so line N of
// the first block is line N of the code. An unterminated last block runs to the end of the
// reply. Fails with kParse when the reply holds no fenced block at all.
Result<ExtractedCode> ExtractProgramCode(std::string_view reply);

}  // namespace ifl::program
