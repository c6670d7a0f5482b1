#include "llm/chat.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

namespace ifl::llm {

namespace {

// Field<T>() for an integer T, refusing a number outside T's range: nlohmann's get<T>() of a
// double out of range is undefined behaviour (UBSan, fuzz/transcript). A float in range is
// truncated as get<T>() does.
template <typename T>
Result<T> IntegerField(const Json& object, std::string_view key, std::string_view where) {
  static_assert(std::is_integral_v<T>);
  IFL_ASSIGN_OR_RETURN(const Json value, Field<Json>(object, key, where));
  std::optional<std::int64_t> i;
  if (value.is_number_unsigned()) {
    if (std::in_range<std::int64_t>(value.get<std::uint64_t>())) i = value.get<std::int64_t>();
  } else if (value.is_number_integer()) {
    i = value.get<std::int64_t>();
  } else if (value.is_number_float()) {
    const double d = std::trunc(value.get<double>());
    // [-2^63, 2^63) holds every int64 and is exact in a double.
    if (d >= -9223372036854775808.0 && d < 9223372036854775808.0) {
      i = static_cast<std::int64_t>(d);
    }
  } else {
    return MakeError(ErrorCode::kParse,
                     fmt::format("field '{}' has the wrong type ({})", key, value.type_name()),
                     std::string(where));
  }
  if (!i || !std::in_range<T>(*i)) {
    return MakeError(ErrorCode::kParse,
                     fmt::format("field '{}' is out of range ({})", key, value.dump()),
                     std::string(where));
  }
  return static_cast<T>(*i);
}

}  // namespace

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
    if (json.contains("seed")) {
      IFL_ASSIGN_OR_RETURN(options.seed, IntegerField<std::int64_t>(json, "seed", where));
    }
    if (json.contains("max_tokens")) {
      IFL_ASSIGN_OR_RETURN(options.max_tokens, IntegerField<int>(json, "max_tokens", where));
    }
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
  response.finish_reason = "unknown";
  if (json.contains("finish_reason")) {
    IFL_ASSIGN_OR_RETURN(response.finish_reason, Field<std::string>(json, "finish_reason", where));
  }
  if (json.contains("latency_ms") && json["latency_ms"].is_number()) {
    response.latency_ms = json["latency_ms"].get<double>();
  }
  if (auto it = json.find("usage"); it != json.end() && it->is_object()) {
    const std::string at = fmt::format("{}.usage", where);
    IFL_ASSIGN_OR_RETURN(response.usage.prompt_tokens,
                         IntegerField<std::int64_t>(*it, "prompt_tokens", at));
    IFL_ASSIGN_OR_RETURN(response.usage.completion_tokens,
                         IntegerField<std::int64_t>(*it, "completion_tokens", at));
    response.usage.total_tokens = response.usage.prompt_tokens + response.usage.completion_tokens;
    if (it->contains("total_tokens")) {
      IFL_ASSIGN_OR_RETURN(response.usage.total_tokens,
                           IntegerField<std::int64_t>(*it, "total_tokens", at));
    }
    response.usage.reported = true;
  }
  return response;
}

}  // namespace ifl::llm
