// The one interface every model call goes through: Provider::Chat(messages, options).
// Implementations: OpenAiProvider, ReplayProvider, ExchangeProvider, CommandProvider; and
// the decorators RecordProvider, CachingProvider, LimitedProvider, AccountedProvider.
// Every implementation is safe to call from several threads at once.
#pragma once

#include <string>
#include <vector>

#include "core/error.h"
#include "llm/chat.h"
#include "llm/message.h"

namespace ifl::llm {

class Provider {
 public:
  virtual ~Provider() = default;

  virtual Result<ChatResponse> Chat(const std::vector<Message>& messages,
                                    const ChatOptions& options) = 0;

  // The model name requests are recorded and cached under (e.g. "gpt-4o").
  virtual std::string Model() const = 0;
  // A stable description of where answers come from ("openai:gpt-4o@https://..."); it is
  // part of the cache key, so the same model name on two servers is cached apart.
  virtual std::string Describe() const = 0;
};

}  // namespace ifl::llm
