// One model call of an agent as the episode record keeps it (messages, reply, parse
// diagnostics, tokens, latency), and AskParsed: send a chat, parse the reply, and when the
// reply is malformed re-ask once with the diagnostics before reporting the failure.
#pragma once

#include <fmt/core.h>

#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "llm/chat.h"
#include "llm/message.h"
#include "llm/provider.h"

namespace ifl::agents {

struct ModelExchange {
  std::string role;     // "planner", "codegen", "constraints"
  std::string purpose;  // "construct", "revise", "generate", "repair", "diagnose"
  int round = 0;        // feedback round of the episode
  int attempt = 1;      // 2 for the re-ask
  std::vector<llm::Message> messages;
  std::string reply;
  std::string error;  // provider error or parse diagnostics; empty when the reply was used
  llm::Usage usage;
  double latency_ms = 0.0;
  bool cached = false;
};
// A record's copy of the exchange: attached images keep their type, size and the SHA-256 of
// their base64 text, not the bytes (the transcript of the run keeps those).
Json ToJson(const ModelExchange& exchange);
Json MessagesWithoutImageBytes(const std::vector<llm::Message>& messages);

// Where an agent's calls go and where they are logged.
struct AgentContext {
  llm::Provider* provider = nullptr;
  llm::ChatOptions options;                   // temperature, seed, episode tag, accounting
  std::vector<ModelExchange>* log = nullptr;  // every call is appended (may be null)
  int round = 0;
};

template <typename T>
using ReplyParser = std::function<Result<T>(std::string_view reply)>;

// Sends `messages` (tagged with `role`), parses the reply; on a parse error appends the reply
// and a re-ask (prompts/roles/reask.md with the diagnostics) and tries once more. A provider
// error is returned at once. The final error says the reply was unusable after a re-ask.
template <typename T>
Result<T> AskParsed(AgentContext& context, std::string_view role, std::string_view purpose,
                    std::vector<llm::Message> messages, const ReplyParser<T>& parse);

namespace detail {
// One call; fills `exchange` and returns the reply text.
Result<std::string> CallOnce(AgentContext& context, std::string_view role, std::string_view purpose,
                             int attempt, const std::vector<llm::Message>& messages,
                             ModelExchange& exchange);
Result<llm::Message> ReaskMessage(const Error& diagnostics);
void Log(AgentContext& context, ModelExchange exchange);
}  // namespace detail

template <typename T>
Result<T> AskParsed(AgentContext& context, std::string_view role, std::string_view purpose,
                    std::vector<llm::Message> messages, const ReplyParser<T>& parse) {
  Error last;
  for (int attempt = 1; attempt <= 2; ++attempt) {
    ModelExchange exchange;
    auto reply = detail::CallOnce(context, role, purpose, attempt, messages, exchange);
    if (!reply) {
      exchange.error = reply.error().ToString();
      detail::Log(context, std::move(exchange));
      return std::unexpected(reply.error().WithContext(fmt::format("{} model call", role)));
    }
    auto parsed = parse(*reply);
    if (parsed) {
      detail::Log(context, std::move(exchange));
      return parsed;
    }
    last = parsed.error();
    exchange.error = last.ToString();
    detail::Log(context, std::move(exchange));
    if (attempt == 2) break;
    IFL_ASSIGN_OR_RETURN(llm::Message reask, detail::ReaskMessage(last));
    messages.push_back(llm::Message::Assistant(*reply));
    messages.push_back(std::move(reask));
  }
  return MakeError(
      ErrorCode::kParse,
      fmt::format("the {} reply was unusable after one re-ask: {}", role, last.ToString()),
      last.where);
}

}  // namespace ifl::agents
