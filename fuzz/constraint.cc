// The constraint notation: the Constraint Generator's reply reader (a JSON object, fenced or in
// prose, or a plain line) and the parser under it, on the same input.
#include <cstddef>
#include <cstdint>

#include "constraints/constraint_reply.h"
#include "constraints/parser.h"
#include "constraints/printer.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ifl::fuzz::AsText(data, size);
  if (auto c = ifl::constraints::ParseConstraint(text)) {
    (void)ifl::constraints::ParseConstraint(ifl::constraints::Print(*c));
  } else {
    (void)c.error().ToString();
  }
  (void)ifl::constraints::ParseTerm(text);
  if (auto reply = ifl::constraints::ParseConstraintReply(text)) {
    (void)ifl::constraints::Print(reply->constraint);
  } else {
    (void)reply.error().ToString();
  }
  return 0;
}
