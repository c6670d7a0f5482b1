#include "llm/concurrency_limit.h"

#include <algorithm>

#include "core/check.h"

namespace ifl::llm {

ConcurrencyLimit::ConcurrencyLimit(std::shared_ptr<Provider> inner, int max_in_flight)
    : inner_(std::move(inner)), max_(max_in_flight) {
  IFL_CHECK(max_ >= 1, "max_in_flight must be at least 1, got {}", max_);
}

int ConcurrencyLimit::peak_in_flight() const {
  std::lock_guard lock(mutex_);
  return peak_;
}

Result<ChatResponse> ConcurrencyLimit::Chat(const std::vector<Message>& messages,
                                            const ChatOptions& options) {
  {
    std::unique_lock lock(mutex_);
    const std::uint64_t ticket = next_ticket_++;
    cv_.wait(lock, [&] { return ticket == serving_ && in_flight_ < max_; });
    ++serving_;
    ++in_flight_;
    peak_ = std::max(peak_, in_flight_);
  }
  cv_.notify_all();  // the next ticket may enter if there is room
  auto response = inner_->Chat(messages, options);
  {
    std::lock_guard lock(mutex_);
    --in_flight_;
  }
  cv_.notify_all();
  return response;
}

}  // namespace ifl::llm
