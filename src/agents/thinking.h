// Replies of reasoning models that wrap their thoughts in <think>...</think>: the thoughts may
// hold drafts (a first graph, a first program), so the agents read only what follows them and
// record that they did.
#pragma once

#include <string>
#include <string_view>

namespace ifl::agents {

struct WithoutThinking {
  std::string text;  // the reply without its <think> sections
  std::string note;  // "ignored the reply's <think> section (812 characters)", or empty
};

// Removes every <think>...</think> section (tags matched case-insensitively). An unclosed
// <think> is left alone: then the whole reply may be thinking and nothing else is there to read.
WithoutThinking StripThinking(std::string_view reply);

}  // namespace ifl::agents
