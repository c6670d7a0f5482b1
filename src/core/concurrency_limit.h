// ConcurrencyLimit: at most N holders at once (e.g. model requests in flight across all
// episodes), admitted in FIFO order of arrival. A holder keeps a Permit from Acquire() for the
// duration of its work. A limit of 0 means unlimited. Shared by llm (LimitedProvider, the
// provider chain's limit) and eval (the runner's --llm-concurrency limit for all episodes).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <utility>

namespace ifl {

class ConcurrencyLimit {
 public:
  // `limit` >= 0 (0: unlimited); a negative limit is a bug.
  explicit ConcurrencyLimit(int limit);
  ConcurrencyLimit(const ConcurrencyLimit&) = delete;
  ConcurrencyLimit& operator=(const ConcurrencyLimit&) = delete;

  // Holds one slot from construction to destruction.
  class Permit {
   public:
    Permit(Permit&& other) noexcept : limit_(std::exchange(other.limit_, nullptr)) {}
    Permit(const Permit&) = delete;
    Permit& operator=(const Permit&) = delete;
    Permit& operator=(Permit&&) = delete;
    ~Permit() {
      if (limit_) limit_->Release();
    }

   private:
    friend class ConcurrencyLimit;
    explicit Permit(ConcurrencyLimit& limit) : limit_(&limit) {}
    ConcurrencyLimit* limit_;
  };

  // Blocks until every earlier caller has been admitted and a slot is free.
  [[nodiscard]] Permit Acquire();
  int limit() const { return limit_; }
  // The most slots ever held at once (for tests and the run summary).
  int peak() const;
  // Callers blocked in Acquire() right now.
  int waiting() const;

 private:
  void Release();

  const int limit_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  int in_use_ = 0;
  int peak_ = 0;
  std::uint64_t next_ticket_ = 0;
  std::uint64_t serving_ = 0;  // tickets below this have been admitted
};

}  // namespace ifl
