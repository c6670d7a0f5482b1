// The host's readers of the sandbox worker's answers. Model-written code runs in the worker
// and can write to its socket, so any bytes may arrive:
// - input starting with '{': one JSON reply line of `load`/`ground` (program/worker_reply.h:
//   "ok", "stdout", the "error" object, the "domain" entries);
// - otherwise: a `ground` payload in the flat layout (program/ground_batch.h,
//   program/worker/flat_batch.h); the first byte is the number of calls the host asked for.
#include <cstddef>
#include <cstdint>

#include "core/json.h"
#include "fuzz_support.h"
#include "program/ground_batch.h"
#include "program/worker_reply.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text = ifl::fuzz::AsText(data, size);
  if (text.front() == '{') {
    const ifl::Json reply = ifl::Json::parse(text, nullptr, false);
    if (reply.is_discarded() || !reply.is_object()) return 0;
    (void)ifl::program::ReplyOk(reply);
    (void)ifl::program::ReplyText(reply, "stdout");
    (void)ifl::program::ErrorFromJson(reply.contains("error") ? reply["error"] : ifl::Json())
        .FeedbackText();
    (void)ifl::program::DomainFromJson(reply.contains("domain") ? reply["domain"] : ifl::Json());
    return 0;
  }
  const std::size_t count = data[0];
  const std::string_view payload = text.substr(1);
  if (auto answers = ifl::program::DecodeGroundResponse(payload, count)) {
    for (const auto& answer : *answers) {
      if (!answer) (void)answer.error().FeedbackText();
    }
  }
  return 0;
}
