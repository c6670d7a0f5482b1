// Aggregation of episode summaries per (task, method) cell: success rate, feedback rounds and
// wall-clock latency (mean ± population std, as the paper's Tables 6 and 7), model calls,
// tokens, CCSP samples and time, and model time separated from everything else.
#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "eval/episode_summary.h"

namespace ifl::eval {

// Mean and population standard deviation (divide by n) of the reported values; `n` counts
// them. Population std matches the paper (Table 6's 0.50 ± 1.50 is one 5 among ten zeros).
struct MeanStd {
  int n = 0;
  double mean = 0.0;
  double std = 0.0;
};

MeanStd ComputeMeanStd(std::span<const double> values);

struct CellMetrics {
  std::string task;
  std::string method;
  int episodes = 0;
  int successes = 0;
  double SuccessRate() const { return episodes > 0 ? double(successes) / episodes : 0.0; }

  MeanStd feedback_rounds;  // every episode
  MeanStd wall_seconds;     // episodes that report wall time
  MeanStd model_seconds;    // time waiting for the model
  MeanStd other_seconds;    // wall minus model: sandbox, CCSP, twin, bookkeeping
  MeanStd ccsp_seconds;
  MeanStd model_calls;
  MeanStd tokens;  // prompt + completion
  MeanStd ccsp_samples;
  long long total_model_calls = 0;
  long long total_tokens = 0;
  long long total_ccsp_samples = 0;
};

using CellKey = std::pair<std::string, std::string>;  // (task, method)

// One cell per (task, method) present in `episodes`.
std::map<CellKey, CellMetrics> Aggregate(std::span<const EpisodeSummary> episodes);

// The cell over every task of `method` (task = "*"), for averages across tasks.
CellMetrics AggregateMethod(std::span<const EpisodeSummary> episodes, const std::string& method);

}  // namespace ifl::eval
