// The transcript reader (replay:, run --resume; docs/llm-transcripts.md): JSON lines of
// request/response pairs, every request normalised through the typed parsers.
#include "llm/transcript.h"

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = ifl::fuzz::WriteScratch("transcript.jsonl", ifl::fuzz::AsText(data, size));
  if (auto entries = ifl::llm::ReadTranscript(path)) {
    // A replayed entry is written again by record: (what --resume keeps).
    for (const auto& entry : *entries) (void)ifl::llm::TranscriptLine(entry);
  } else {
    (void)entries.error().ToString();
  }
  return 0;
}
