// LLM³'s action list: code extraction from the reply, then the literal-list parser
// (agents/action_list.h), and the parser alone on the raw input.
#include "agents/action_list.h"

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ifl::fuzz::AsText(data, size);
  if (auto reply = ifl::agents::ParseActionListReply(text); !reply) {
    (void)reply.error().ToString();
  }
  if (auto plan = ifl::agents::ParseActionList(text); !plan) {
    (void)plan.error().ToString();
  }
  return 0;
}
