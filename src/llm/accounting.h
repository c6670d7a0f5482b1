// Accounting: thread-safe counts of model calls, tokens and latency, broken down per
// episode and per agent role. Requests are tagged through ChatOptions::role/episode; an
// AccountedProvider records every call into the Accounting objects it is given (a global
// one from the factory, and ChatOptions::accounting, e.g. one per episode).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "core/json.h"
#include "llm/provider.h"

namespace ifl::llm {

struct CallStats {
  std::int64_t calls = 0;     // successful calls, cached ones included
  std::int64_t cached = 0;    // of which served by the cache or a replay
  std::int64_t failures = 0;  // calls that returned an error
  std::int64_t retries = 0;   // extra HTTP attempts
  std::int64_t prompt_tokens = 0;
  std::int64_t completion_tokens = 0;
  std::int64_t unreported_usage = 0;  // successful calls whose server sent no token counts
  double latency_ms = 0.0;            // summed over calls

  void Add(const CallStats& other);
  Json ToJson() const;
  bool operator==(const CallStats&) const = default;
};

class Accounting {
 public:
  void RecordSuccess(const ChatOptions& options, const ChatResponse& response);
  void RecordFailure(const ChatOptions& options, double latency_ms);

  CallStats Total() const;
  // Untagged calls appear under "".
  std::map<std::string, CallStats> ByRole() const;
  std::map<std::string, CallStats> ByEpisode() const;
  CallStats For(std::string_view episode, std::string_view role) const;

  // {"total": {...}, "by_role": {...}, "by_episode": {...}}
  Json ToJson() const;

 private:
  void Update(const ChatOptions& options, const CallStats& delta);

  mutable std::mutex mutex_;
  std::map<std::pair<std::string, std::string>, CallStats> cells_;  // (episode, role)
};

// Records every call into `global` (may be null) and into the request's own
// ChatOptions::accounting (when set).
class AccountedProvider final : public Provider {
 public:
  AccountedProvider(std::shared_ptr<Provider> inner, std::shared_ptr<Accounting> global)
      : inner_(std::move(inner)), global_(std::move(global)) {}

  Result<ChatResponse> Chat(const std::vector<Message>& messages,
                            const ChatOptions& options) override;
  std::string Model() const override { return inner_->Model(); }
  std::string Describe() const override { return inner_->Describe(); }

 private:
  std::shared_ptr<Provider> inner_;
  std::shared_ptr<Accounting> global_;
};

}  // namespace ifl::llm
