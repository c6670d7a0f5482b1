// The values of one model call: ChatOptions (sampling settings and accounting tags),
// ChatResponse (text, token usage, latency, model, finish reason) and their JSON forms.
// The request JSON is the one format that transcripts, the cache key, exchange files and
// the command provider all use (see docs/llm-transcripts.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "llm/message.h"

namespace ifl::llm {

class Accounting;

struct ChatOptions {
  double temperature = 0.0;
  std::optional<std::int64_t> seed;
  std::optional<int> max_tokens;
  std::vector<std::string> stop;
  // false: never serve this call from the cache nor store it there.
  bool use_cache = true;

  // Accounting tags: not sent to the model, not part of the cache key or replay match.
  std::string role;     // agent role, e.g. "planner", "codegen"
  std::string episode;  // episode id, e.g. "blocks/7/seed3"
  // When set, this call is also counted here (e.g. one Accounting per episode).
  Accounting* accounting = nullptr;
};

struct Usage {
  std::int64_t prompt_tokens = 0;
  std::int64_t completion_tokens = 0;
  std::int64_t total_tokens = 0;
  bool reported = false;  // false when the server sent no usage (zeros are not counts then)

  bool operator==(const Usage&) const = default;
};

struct ChatResponse {
  std::string text;
  std::string model;          // as reported by the server, else the requested model
  std::string finish_reason;  // "stop", "length", ...; "unknown" when the server sent none
  Usage usage;
  double latency_ms = 0.0;  // wall time of the whole call, retries included
  int attempts = 1;         // HTTP attempts (1 = no retry)
  bool cached = false;      // served by the cache or a replay, not by a model
};

// The model-relevant part of a request: what a cache key and a replay match are made of.
// {"model": ..., "messages": [...], "options": {"temperature": 0, "seed": 1, ...}}
Json RequestToJson(std::string_view model, const std::vector<Message>& messages,
                   const ChatOptions& options);
// The sampling options as JSON; absent optionals are left out.
Json OptionsToJson(const ChatOptions& options);
// Reads the sampling options back (tags stay empty).
Result<ChatOptions> OptionsFromJson(const Json& json, std::string_view where);

Json ResponseToJson(const ChatResponse& response);
Result<ChatResponse> ResponseFromJson(const Json& json, std::string_view where);

}  // namespace ifl::llm
