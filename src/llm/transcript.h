// Transcripts: JSON lines, one request/answer pair per line, shared by record: and replay:
// (format in docs/llm-transcripts.md). TranscriptWriter appends whole lines under a lock,
// so a crash loses at most the line being written and never earlier ones.
#pragma once

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "llm/chat.h"

namespace ifl::llm {

struct TranscriptEntry {
  Json request;  // RequestToJson(): model, messages, options (normalised)
  ChatResponse response;
  std::string role;  // accounting tags, informational
  std::string episode;
  int line = 0;  // 1-based line in the file it was read from
};

// One line of a transcript (no trailing newline).
std::string TranscriptLine(const TranscriptEntry& entry);

// Reads every entry; a malformed line is an error located as "FILE:LINE".
// Blank lines are skipped.
Result<std::vector<TranscriptEntry>> ReadTranscript(const std::filesystem::path& path);

// Rebuilds a request JSON through the typed parsers, so that a hand-edited transcript
// ("temperature": 0 vs 0.0, key order) compares equal to what the code produces.
Result<Json> NormaliseRequest(const Json& request, std::string_view where);

class TranscriptWriter {
 public:
  explicit TranscriptWriter(std::filesystem::path path) : path_(std::move(path)) {}

  Status Append(const TranscriptEntry& entry);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::mutex mutex_;
};

}  // namespace ifl::llm
