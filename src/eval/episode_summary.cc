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

Result<bool> RequiredBool(const Json& object, std::string_view key, std::string_view where,
                          std::string_view prefix) {
  const std::string path = fmt::format("{}/{}", prefix, key);
  auto it = object.find(key);
  if (it == object.end()) return FieldError(where, path, "missing field");
  if (!it->is_boolean()) {
    return FieldError(where, path, fmt::format("expected true or false, got {}", it->type_name()));
  }
  return it->get<bool>();
}

// The object at object[key], or an empty object when absent or null.
Result<const Json*> OptionalObject(const Json& object, std::string_view key, std::string_view where,
                                   std::string_view path) {
  static const Json kEmpty = Json::object();
  auto it = object.find(key);
  if (it == object.end() || it->is_null()) return &kEmpty;
  if (!it->is_object()) return FieldError(where, path, "expected an object");
  return &*it;
}

// The methods' record (docs/episode-record.md, schema "instructflow.episode/1"): success and
// feedback rounds under "result", wall time under "timings", model calls, tokens and model
// latency under "tokens.total", CCSP samples and time summed over rounds[].check.ccsp.
Status ReadEpisodeSchema(const Json& record, std::string_view where, EpisodeSummary& s) {
  IFL_ASSIGN_OR_RETURN(const Json* result, OptionalObject(record, "result", where, "/result"));
  IFL_ASSIGN_OR_RETURN(s.success, RequiredBool(*result, "success", where, "/result"));
  IFL_ASSIGN_OR_RETURN(auto rounds,
                       OptionalNumber<int>(*result, "feedback_rounds", where, "/result"));
  s.feedback_rounds = rounds.value_or(0);
  IFL_ASSIGN_OR_RETURN(const Json* timings, OptionalObject(record, "timings", where, "/timings"));
  IFL_ASSIGN_OR_RETURN(s.wall_seconds,
                       OptionalNumber<double>(*timings, "total_seconds", where, "/timings"));
  IFL_ASSIGN_OR_RETURN(const Json* tokens, OptionalObject(record, "tokens", where, "/tokens"));
  IFL_ASSIGN_OR_RETURN(const Json* total, OptionalObject(*tokens, "total", where, "/tokens/total"));
  const std::string_view t = "/tokens/total";
  IFL_ASSIGN_OR_RETURN(s.model_calls, OptionalNumber<int>(*total, "calls", where, t));
  IFL_ASSIGN_OR_RETURN(s.prompt_tokens,
                       OptionalNumber<long long>(*total, "prompt_tokens", where, t));
  IFL_ASSIGN_OR_RETURN(s.completion_tokens,
                       OptionalNumber<long long>(*total, "completion_tokens", where, t));
  IFL_ASSIGN_OR_RETURN(auto latency_ms, OptionalNumber<double>(*total, "latency_ms", where, t));
  if (latency_ms) s.model_seconds = *latency_ms / 1000.0;
  auto rounds_it = record.find("rounds");
  if (rounds_it == record.end() || rounds_it->is_null()) return {};
  if (!rounds_it->is_array()) return FieldError(where, "/rounds", "expected an array");
  for (std::size_t i = 0; i < rounds_it->size(); ++i) {
    const Json& round = (*rounds_it)[i];
    const std::string rp = fmt::format("/rounds/{}", i);
    if (!round.is_object()) return FieldError(where, rp, "expected an object");
    IFL_ASSIGN_OR_RETURN(const Json* check, OptionalObject(round, "check", where, rp + "/check"));
    IFL_ASSIGN_OR_RETURN(const Json* ccsp,
                         OptionalObject(*check, "ccsp", where, rp + "/check/ccsp"));
    IFL_ASSIGN_OR_RETURN(
        auto samples, OptionalNumber<long long>(*ccsp, "samples_used", where, rp + "/check/ccsp"));
    if (samples) s.ccsp_samples = s.ccsp_samples.value_or(0) + *samples;
    IFL_ASSIGN_OR_RETURN(const Json* timing,
                         OptionalObject(*ccsp, "timing", where, rp + "/check/ccsp/timing"));
    IFL_ASSIGN_OR_RETURN(auto seconds, OptionalNumber<double>(*timing, "total_seconds", where,
                                                              rp + "/check/ccsp/timing"));
    if (seconds) s.ccsp_seconds = s.ccsp_seconds.value_or(0.0) + *seconds;
  }
  return {};
}

}  // namespace

void CountGoalVerdicts(const Json& record, EpisodeSummary& s) {
  s.vlm_compared = s.vlm_agreed = s.vlm_false_positives = s.vlm_false_negatives = 0;
  auto rounds = record.find("rounds");
  if (rounds == record.end() || !rounds->is_array()) return;
  for (const Json& round : *rounds) {
    const Json* v = nullptr;
    try {
      v = &round.at("check").at("goal").at("details").at("verdicts");
    } catch (const Json::exception&) {
      continue;
    }
    if (!v->is_object() || !v->contains("agree") || !(*v)["agree"].is_boolean()) continue;
    ++s.vlm_compared;
    if ((*v)["agree"].get<bool>()) {
      ++s.vlm_agreed;
    } else if (v->contains("vlm") && (*v)["vlm"].is_object() && (*v)["vlm"].value("met", false)) {
      ++s.vlm_false_positives;
    } else {
      ++s.vlm_false_negatives;
    }
  }
}

Result<EpisodeSummary> SummaryFromRecord(const Json& record, std::string_view where) {
  if (!record.is_object()) {
    return FieldError(where, "/",
                      fmt::format("an episode record is an object, got {}", record.type_name()));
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
  auto noise = record.find("noise");
  IFL_ASSIGN_OR_RETURN(s.key.noise,
                       NoiseConditionFromJson(noise == record.end() ? nullptr : &*noise,
                                              fmt::format("{}: /noise", where)));

  if (auto schema = record.find("schema");
      schema != record.end() && schema->is_string() &&
      schema->get<std::string>().starts_with("instructflow.episode/")) {
    IFL_TRY(ReadEpisodeSchema(record, where, s));
    CountGoalVerdicts(record, s);
    return s;
  }

  IFL_ASSIGN_OR_RETURN(s.success, RequiredBool(record, "success", where, ""));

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
