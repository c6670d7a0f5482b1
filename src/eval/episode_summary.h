// The metrics of one finished episode, read from its episode record: either the methods'
// record (schema "instructflow.episode/1", docs/episode-record.md) or the flat bench form
// (docs/bench.md: task, method, seed, success, optional "metrics"). Required: task, method,
// seed and success; every metric is optional and reads as "not reported" when absent. The
// noise condition of a robustness run is the record's "noise" object (absent = clean).
#pragma once

#include <optional>
#include <string>

#include "core/error.h"
#include "core/json.h"
#include "eval/episode_key.h"

namespace ifl::eval {

struct EpisodeSummary {
  EpisodeKey key;
  bool success = false;
  // Feedback rounds used (0 = the first program passed or no feedback was allowed).
  int feedback_rounds = 0;
  // Wall-clock seconds of the whole episode, and the part spent waiting for the model.
  std::optional<double> wall_seconds;
  std::optional<double> model_seconds;
  std::optional<int> model_calls;
  std::optional<long long> prompt_tokens;
  std::optional<long long> completion_tokens;
  std::optional<long long> ccsp_samples;
  std::optional<double> ccsp_seconds;
  // The goal checks of `--goal-check vlm|both` (rounds[].check.goal.details.verdicts): the
  // executions judged by both the programmatic check and the VLM, and how many of those the
  // two verdicts agreed on; the VLM's false positives (met, programmatic not) and negatives.
  int vlm_compared = 0;
  int vlm_agreed = 0;
  int vlm_false_positives = 0;
  int vlm_false_negatives = 0;

  // Wall time minus model time, when both are known (clamped at 0).
  std::optional<double> OtherSeconds() const;
  // prompt + completion tokens, when at least one is known.
  std::optional<long long> TotalTokens() const;
};

// The vlm_* counts of `record` (rounds[].check.goal.details.verdicts); zero without any.
void CountGoalVerdicts(const Json& record, EpisodeSummary& summary);

// Reads the summary of `record`. `where` names the record in messages ("ep.json"); errors
// carry a JSON path such as "ep.json: /metrics/wall_seconds".
Result<EpisodeSummary> SummaryFromRecord(const Json& record, std::string_view where = "record");

}  // namespace ifl::eval
