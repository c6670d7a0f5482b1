#include "eval/episode_summary.h"

#include <fmt/core.h>

#include <algorithm>

namespace ifl::eval {

std::optional<double> EpisodeSummary::OtherSeconds() const {
  if (!wall_seconds || !model_seconds) return std::nullopt;
  return std::max(0.0, *wall_seconds - *model_seconds);
}

std::optional<long long> EpisodeSummary::TotalTokens() const {
  if (!prompt_tokens && !completion_tokens) return std::nullopt;
  return prompt_tokens.value_or(0) + completion_tokens.value_or(0);
}

namespace {

std::unexpected<Error> FieldError(std::string_view where, std::string_view path,
                                  std::string message) {
  return MakeError(ErrorCode::kParse, std::move(message), fmt::format("{}: {}", where, path));
}

// A non-negative number at object[key]; absent or null gives nullopt.
template <typename T>
Result<std::optional<T>> OptionalNumber(const Json& object, std::string_view key,
                                        std::string_view where, std::string_view prefix) {
  const std::string path = fmt::format("{}/{}", prefix, key);
  auto it = object.find(key);
  if (it == object.end() || it->is_null()) return std::optional<T>{};
  if (!it->is_number()) {
    return FieldError(where, path, fmt::format("expected a number, got {}", it->type_name()));
  }
  if constexpr (std::is_integral_v<T>) {
    if (!it->is_number_integer() && !it->is_number_unsigned()) {
      return FieldError(where, path, "expected an integer");
    }
  }
  const double value = it->get<double>();
  if (value < 0) return FieldError(where, path, fmt::format("must not be negative, got {}", value));
  return std::optional<T>(it->get<T>());
}

}  // namespace

Result<EpisodeSummary> SummaryFromRecord(const Json& record, std::string_view where) {
  if (!record.is_object()) {
    return FieldError(where, "/", fmt::format("an episode record is an object, got {}",
                                              record.type_name()));
  }
  EpisodeSummary s;
  auto text = [&](std::string_view key) -> Result<std::string> {
    auto it = record.find(key);
    if (it == record.end()) return FieldError(where, fmt::format("/{}", key), "missing field");
    if (!it->is_string() || it->get<std::string>().empty()) {
      return FieldError(where, fmt::format("/{}", key), "expected a non-empty string");
    }
    return it->get<std::string>();
  };
  IFL_ASSIGN_OR_RETURN(s.key.task, text("task"));
  IFL_ASSIGN_OR_RETURN(s.key.method, text("method"));
  auto seed = record.find("seed");
  if (seed == record.end()) return FieldError(where, "/seed", "missing field");
  if (!seed->is_number_integer()) return FieldError(where, "/seed", "expected an integer");
  s.key.seed = seed->get<int>();
  auto success = record.find("success");
  if (success == record.end()) return FieldError(where, "/success", "missing field");
  if (!success->is_boolean()) {
    return FieldError(where, "/success",
                      fmt::format("expected true or false, got {}", success->type_name()));
  }
  s.success = success->get<bool>();

  // Metrics live in "metrics"; a record without that object reports none of them.
  static const Json kEmpty = Json::object();
  const Json* metrics = &kEmpty;
  if (auto it = record.find("metrics"); it != record.end() && !it->is_null()) {
    if (!it->is_object()) return FieldError(where, "/metrics", "expected an object");
    metrics = &*it;
  }
  const std::string_view m = "/metrics";
  IFL_ASSIGN_OR_RETURN(auto rounds, OptionalNumber<int>(*metrics, "feedback_rounds", where, m));
  s.feedback_rounds = rounds.value_or(0);
  IFL_ASSIGN_OR_RETURN(s.wall_seconds, OptionalNumber<double>(*metrics, "wall_seconds", where, m));
  IFL_ASSIGN_OR_RETURN(s.model_seconds,
                       OptionalNumber<double>(*metrics, "model_seconds", where, m));
  IFL_ASSIGN_OR_RETURN(s.model_calls, OptionalNumber<int>(*metrics, "model_calls", where, m));
  IFL_ASSIGN_OR_RETURN(s.prompt_tokens,
                       OptionalNumber<long long>(*metrics, "prompt_tokens", where, m));
  IFL_ASSIGN_OR_RETURN(s.completion_tokens,
                       OptionalNumber<long long>(*metrics, "completion_tokens", where, m));
  IFL_ASSIGN_OR_RETURN(s.ccsp_samples,
                       OptionalNumber<long long>(*metrics, "ccsp_samples", where, m));
  IFL_ASSIGN_OR_RETURN(s.ccsp_seconds, OptionalNumber<double>(*metrics, "ccsp_seconds", where, m));
  return s;
}

}  // namespace ifl::eval
