#include "core/concurrency_limit.h"

#include <algorithm>

#include "core/check.h"

namespace ifl {

ConcurrencyLimit::ConcurrencyLimit(int limit) : limit_(limit) {
  IFL_CHECK(limit_ >= 0, "a concurrency limit must be 0 (unlimited) or more, got {}", limit_);
}

ConcurrencyLimit::Permit ConcurrencyLimit::Acquire() {
  {
    std::unique_lock lock(mutex_);
    const std::uint64_t ticket = next_ticket_++;
    cv_.wait(lock, [&] { return ticket == serving_ && (limit_ == 0 || in_use_ < limit_); });
    ++serving_;
    ++in_use_;
    peak_ = std::max(peak_, in_use_);
  }
  cv_.notify_all();  // the next ticket may enter if there is room
  return Permit(*this);
}

void ConcurrencyLimit::Release() {
  {
    std::lock_guard lock(mutex_);
    --in_use_;
  }
  cv_.notify_all();
}

int ConcurrencyLimit::peak() const {
  std::lock_guard lock(mutex_);
  return peak_;
}

int ConcurrencyLimit::waiting() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(next_ticket_ - serving_);
}

}  // namespace ifl
