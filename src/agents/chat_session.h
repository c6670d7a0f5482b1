// One cumulative conversation with a model role, as the baselines keep it (PRoC3S and LLM³
// talk to the model in a single chat per episode): the system preamble, then every user turn
// and the reply that was used, a re-ask and the reply it answered included, so each call sees
// the whole history. Every call is still logged as a ModelExchange in the context's log.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "agents/model_exchange.h"
#include "core/error.h"
#include "llm/message.h"

namespace ifl::agents {

class ChatSession {
 public:
  ChatSession(std::string role, std::string system)
      : role_(std::move(role)), messages_{llm::Message::System(std::move(system))} {}

  const std::string& role() const { return role_; }
  const std::vector<llm::Message>& messages() const { return messages_; }
  // Model calls answered so far (re-asks count).
  int calls() const { return calls_; }

  // Appends `user`, asks (with one re-ask on a malformed reply, model_exchange.h) and, when a
  // reply parses, appends what was exchanged: a re-ask keeps the rejected reply and the re-ask
  // message in the history. On an error the history keeps the user turn only.
  template <typename T>
  Result<T> Ask(AgentContext& context, std::string_view purpose, std::string user,
                const ReplyParser<T>& parse, std::vector<llm::Image> images = {}) {
    std::vector<ModelExchange> local;
    AgentContext inner = context;
    inner.log = &local;
    messages_.push_back(llm::Message::User(std::move(user), std::move(images)));
    Result<T> out = AskParsed(inner, role_, purpose, messages_, parse);
    calls_ += int(local.size());
    if (out && !local.empty()) {
      messages_ = local.back().messages;
      messages_.push_back(llm::Message::Assistant(local.back().reply));
    }
    if (context.log != nullptr) {
      for (auto& e : local) context.log->push_back(std::move(e));
    }
    return out;
  }

 private:
  std::string role_;
  std::vector<llm::Message> messages_;
  int calls_ = 0;
};

}  // namespace ifl::agents
