#include "llm/limited_provider.h"

#include "core/check.h"

namespace ifl::llm {

LimitedProvider::LimitedProvider(std::shared_ptr<Provider> inner, int max_in_flight)
    : inner_(std::move(inner)), owned_(nullptr), limit_(nullptr) {
  IFL_CHECK(max_in_flight >= 1, "max_in_flight must be at least 1, got {}", max_in_flight);
  owned_ = std::make_unique<ConcurrencyLimit>(max_in_flight);
  limit_ = owned_.get();
}

LimitedProvider::LimitedProvider(std::shared_ptr<Provider> inner, ConcurrencyLimit& limit)
    : inner_(std::move(inner)), limit_(&limit) {}

Result<ChatResponse> LimitedProvider::Chat(const std::vector<Message>& messages,
                                           const ChatOptions& options) {
  const auto permit = limit_->Acquire();
  return inner_->Chat(messages, options);
}

}  // namespace ifl::llm
