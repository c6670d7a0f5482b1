#include "agents/model_exchange.h"

#include <fmt/core.h>

#include "agents/prompt_library.h"
#include "core/check.h"
#include "core/sha256.h"

namespace ifl::agents {

Json MessagesWithoutImageBytes(const std::vector<llm::Message>& messages) {
  Json j = llm::ToJson(messages);
  for (std::size_t i = 0; i < messages.size(); ++i) {
    for (std::size_t k = 0; k < messages[i].images.size(); ++k) {
      const llm::Image& image = messages[i].images[k];
      j[i]["images"][k] = {{"mime_type", image.mime_type},
                           {"base64_chars", image.base64.size()},
                           {"sha256", Sha256Hex(image.base64)}};
    }
  }
  return j;
}

Json ToJson(const ModelExchange& e) {
  Json j = {{"role", e.role},
            {"purpose", e.purpose},
            {"round", e.round},
            {"attempt", e.attempt},
            {"messages", MessagesWithoutImageBytes(e.messages)},
            {"reply", e.reply},
            {"error", e.error.empty() ? Json(nullptr) : Json(e.error)},
            {"latency_ms", e.latency_ms},
            {"cached", e.cached}};
  j["usage"] = {{"prompt_tokens", e.usage.prompt_tokens},
                {"completion_tokens", e.usage.completion_tokens},
                {"reported", e.usage.reported}};
  return j;
}

namespace detail {

Result<std::string> CallOnce(AgentContext& context, std::string_view role, std::string_view purpose,
                             int attempt, const std::vector<llm::Message>& messages,
                             ModelExchange& exchange) {
  IFL_CHECK(context.provider != nullptr, "AgentContext without a provider");
  exchange.role = std::string(role);
  exchange.purpose = std::string(purpose);
  exchange.round = context.round;
  exchange.attempt = attempt;
  exchange.messages = messages;
  llm::ChatOptions options = context.options;
  options.role = std::string(role);
  auto response = context.provider->Chat(messages, options);
  if (!response) return std::unexpected(response.error());
  exchange.reply = response->text;
  exchange.usage = response->usage;
  exchange.latency_ms = response->latency_ms;
  exchange.cached = response->cached;
  return response->text;
}

Result<llm::Message> ReaskMessage(const Error& diagnostics) {
  IFL_ASSIGN_OR_RETURN(std::string text,
                       RenderPrompt("roles/reask", {{"diagnostics", diagnostics.ToString()}}));
  return llm::Message::User(std::move(text));
}

void Log(AgentContext& context, ModelExchange exchange) {
  if (context.log != nullptr) context.log->push_back(std::move(exchange));
}

}  // namespace detail

}  // namespace ifl::agents
