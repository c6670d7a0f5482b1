#include "llm/accounting.h"

#include <chrono>

namespace ifl::llm {

void CallStats::Add(const CallStats& o) {
  calls += o.calls;
  cached += o.cached;
  failures += o.failures;
  retries += o.retries;
  prompt_tokens += o.prompt_tokens;
  completion_tokens += o.completion_tokens;
  unreported_usage += o.unreported_usage;
  latency_ms += o.latency_ms;
}

Json CallStats::ToJson() const {
  return {{"calls", calls},
          {"cached", cached},
          {"failures", failures},
          {"retries", retries},
          {"prompt_tokens", prompt_tokens},
          {"completion_tokens", completion_tokens},
          {"unreported_usage", unreported_usage},
          {"latency_ms", latency_ms}};
}

void Accounting::Update(const ChatOptions& options, const CallStats& delta) {
  std::lock_guard lock(mutex_);
  cells_[{options.episode, options.role}].Add(delta);
}

void Accounting::RecordSuccess(const ChatOptions& options, const ChatResponse& response) {
  CallStats delta;
  delta.calls = 1;
  delta.cached = response.cached ? 1 : 0;
  delta.retries = response.attempts > 1 ? response.attempts - 1 : 0;
  if (!response.cached) {  // a cached answer cost no tokens now
    delta.prompt_tokens = response.usage.prompt_tokens;
    delta.completion_tokens = response.usage.completion_tokens;
    delta.unreported_usage = response.usage.reported ? 0 : 1;
  }
  delta.latency_ms = response.latency_ms;
  Update(options, delta);
}

void Accounting::RecordFailure(const ChatOptions& options, double latency_ms) {
  CallStats delta;
  delta.failures = 1;
  delta.latency_ms = latency_ms;
  Update(options, delta);
}

CallStats Accounting::Total() const {
  std::lock_guard lock(mutex_);
  CallStats total;
  for (const auto& [key, stats] : cells_) total.Add(stats);
  return total;
}

std::map<std::string, CallStats> Accounting::ByRole() const {
  std::lock_guard lock(mutex_);
  std::map<std::string, CallStats> out;
  for (const auto& [key, stats] : cells_) out[key.second].Add(stats);
  return out;
}

std::map<std::string, CallStats> Accounting::ByEpisode() const {
  std::lock_guard lock(mutex_);
  std::map<std::string, CallStats> out;
  for (const auto& [key, stats] : cells_) out[key.first].Add(stats);
  return out;
}

CallStats Accounting::For(std::string_view episode, std::string_view role) const {
  std::lock_guard lock(mutex_);
  auto it = cells_.find({std::string(episode), std::string(role)});
  return it == cells_.end() ? CallStats{} : it->second;
}

Json Accounting::ToJson() const {
  Json by_role = Json::object(), by_episode = Json::object();
  for (const auto& [role, stats] : ByRole()) by_role[role] = stats.ToJson();
  for (const auto& [episode, stats] : ByEpisode()) by_episode[episode] = stats.ToJson();
  return {{"total", Total().ToJson()}, {"by_role", by_role}, {"by_episode", by_episode}};
}

Result<ChatResponse> AccountedProvider::Chat(const std::vector<Message>& messages,
                                             const ChatOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  auto response = inner_->Chat(messages, options);
  const double latency_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  // The same object given twice is counted once.
  Accounting* targets[] = {global_.get(),
                           options.accounting == global_.get() ? nullptr : options.accounting};
  for (Accounting* a : targets) {
    if (a == nullptr) continue;
    if (response) {
      a->RecordSuccess(options, *response);
    } else {
      a->RecordFailure(options, latency_ms);
    }
  }
  return response;
}

}  // namespace ifl::llm
