// LimitedProvider: a decorator whose every call into the wrapped provider holds a slot of a
// core ConcurrencyLimit (at most N calls in flight, later callers wait in FIFO order of
// arrival), so parallel episodes share one server without flooding it. The limit is either
// the provider's own (MakeProvider's max_concurrency) or one shared with other providers
// (the bench runner's --llm-concurrency limit, one for all episodes).
#pragma once

#include <memory>

#include "core/concurrency_limit.h"
#include "llm/provider.h"

namespace ifl::llm {

class LimitedProvider final : public Provider {
 public:
  // Owns a limit of `max_in_flight` (>= 1) calls.
  LimitedProvider(std::shared_ptr<Provider> inner, int max_in_flight);
  // Shares `limit` with its other users; it must outlive this provider.
  LimitedProvider(std::shared_ptr<Provider> inner, ConcurrencyLimit& limit);

  Result<ChatResponse> Chat(const std::vector<Message>& messages,
                            const ChatOptions& options) override;
  std::string Model() const override { return inner_->Model(); }
  std::string Describe() const override { return inner_->Describe(); }

  const ConcurrencyLimit& limit() const { return *limit_; }

 private:
  std::shared_ptr<Provider> inner_;
  std::unique_ptr<ConcurrencyLimit> owned_;  // empty when the limit is shared
  ConcurrencyLimit* limit_;
};

}  // namespace ifl::llm
