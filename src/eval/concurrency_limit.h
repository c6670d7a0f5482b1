// A counting limit on concurrent work (e.g. model requests in flight across all episodes).
// The runner creates one and passes it to every episode; a method holds a Permit around each
// model call. A limit of 0 means unlimited.
#pragma once

#include <condition_variable>
#include <mutex>
#include <utility>

namespace ifl::eval {

class ConcurrencyLimit {
 public:
  explicit ConcurrencyLimit(int limit) : limit_(limit) {}
  ConcurrencyLimit(const ConcurrencyLimit&) = delete;
  ConcurrencyLimit& operator=(const ConcurrencyLimit&) = delete;

  // Holds one slot from construction to destruction.
  class Permit {
   public:
    explicit Permit(ConcurrencyLimit& limit) : limit_(&limit) { limit_->AcquireSlot(); }
    Permit(Permit&& other) noexcept : limit_(std::exchange(other.limit_, nullptr)) {}
    Permit(const Permit&) = delete;
    Permit& operator=(const Permit&) = delete;
    Permit& operator=(Permit&&) = delete;
    ~Permit() {
      if (limit_) limit_->Release();
    }

   private:
    ConcurrencyLimit* limit_;
  };

  Permit Acquire() { return Permit(*this); }
  int limit() const { return limit_; }
  // The most slots ever held at once (for tests and the run summary).
  int peak() const;

 private:
  friend class Permit;
  void AcquireSlot();
  void Release();

  const int limit_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  int in_use_ = 0;
  int peak_ = 0;
};

}  // namespace ifl::eval
