// ConcurrencyLimit: a decorator that lets at most N calls into the wrapped provider at once
// (parallel episodes share one server without flooding it); callers beyond N wait in FIFO
// order of arrival.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>

#include "llm/provider.h"

namespace ifl::llm {

class ConcurrencyLimit final : public Provider {
 public:
  ConcurrencyLimit(std::shared_ptr<Provider> inner, int max_in_flight);

  Result<ChatResponse> Chat(const std::vector<Message>& messages,
                            const ChatOptions& options) override;
  std::string Model() const override { return inner_->Model(); }
  std::string Describe() const override { return inner_->Describe(); }

  int max_in_flight() const { return max_; }
  // The most calls that were ever inside the wrapped provider at once.
  int peak_in_flight() const;

 private:
  std::shared_ptr<Provider> inner_;
  const int max_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  int in_flight_ = 0;
  int peak_ = 0;
  std::uint64_t next_ticket_ = 0;
  std::uint64_t serving_ = 0;  // tickets below this have been admitted
};

}  // namespace ifl::llm
