#include "eval/concurrency_limit.h"

#include <algorithm>

namespace ifl::eval {

void ConcurrencyLimit::AcquireSlot() {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] { return limit_ <= 0 || in_use_ < limit_; });
  ++in_use_;
  peak_ = std::max(peak_, in_use_);
}

void ConcurrencyLimit::Release() {
  {
    std::lock_guard lock(mutex_);
    --in_use_;
  }
  cv_.notify_one();
}

int ConcurrencyLimit::peak() const {
  std::lock_guard lock(mutex_);
  return peak_;
}

}  // namespace ifl::eval
