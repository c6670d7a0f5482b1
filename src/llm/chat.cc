#include "llm/chat.h"

#include <fmt/format.h>

namespace ifl::llm {

Json OptionsToJson(const ChatOptions& options) {
  Json json = {{"temperature", options.temperature}};
  if (options.seed) json["seed"] = *options.seed;
  if (options.max_tokens) json["max_tokens"] = *options.max_tokens;
  if (!options.stop.empty()) json["stop"] = options.stop;
  return json;
}

Result<ChatOptions> OptionsFromJson(const Json& json, std::string_view where) {
  ChatOptions options;
  if (!json.is_object()) {
    return MakeError(ErrorCode::kParse, "'options' must be an object", std::string(where));
  }
  try {
    options.temperature = json.value("temperature", 0.0);
    if (json.contains("seed")) options.seed = json["seed"].get<std::int64_t>();
    if (json.contains("max_tokens")) options.max_tokens = json["max_tokens"].get<int>();
    if (json.contains("stop")) options.stop = json["stop"].get<std::vector<std::string>>();
  } catch (const Json::exception& e) {
    return MakeError(ErrorCode::kParse, std::string("bad option: ") + e.what(), std::string(where));
  }
  return options;
}

Json RequestToJson(std::string_view model, const std::vector<Message>& messages,
                   const ChatOptions& options) {
  return {{"model", model}, {"messages", ToJson(messages)}, {"options", OptionsToJson(options)}};
}

Json ResponseToJson(const ChatResponse& response) {
  Json json = {{"text", response.text},
               {"model", response.model},
               {"finish_reason", response.finish_reason},
               {"latency_ms", response.latency_ms}};
  if (response.usage.reported) {
    json["usage"] = {{"prompt_tokens", response.usage.prompt_tokens},
                     {"completion_tokens", response.usage.completion_tokens},
                     {"total_tokens", response.usage.total_tokens}};
  }
  return json;
}

Result<ChatResponse> ResponseFromJson(const Json& json, std::string_view where) {
  ChatResponse response;
  IFL_ASSIGN_OR_RETURN(response.text, Field<std::string>(json, "text", where));
  if (json.contains("model") && json["model"].is_string()) response.model = json["model"];
  response.finish_reason = json.value("finish_reason", std::string("unknown"));
  if (json.contains("latency_ms") && json["latency_ms"].is_number()) {
    response.latency_ms = json["latency_ms"].get<double>();
  }
  if (auto it = json.find("usage"); it != json.end() && it->is_object()) {
    const std::string at = fmt::format("{}.usage", where);
    IFL_ASSIGN_OR_RETURN(response.usage.prompt_tokens,
                         Field<std::int64_t>(*it, "prompt_tokens", at));
    IFL_ASSIGN_OR_RETURN(response.usage.completion_tokens,
                         Field<std::int64_t>(*it, "completion_tokens", at));
    response.usage.total_tokens =
        it->value("total_tokens", response.usage.prompt_tokens + response.usage.completion_tokens);
    response.usage.reported = true;
  }
  return response;
}

}  // namespace ifl::llm
