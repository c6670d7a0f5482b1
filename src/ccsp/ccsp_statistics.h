// What a CCSP run records for the episode record and the constraint generator: counts per
// constraint and per violation kind, the failing-step histogram, and per parameter a summary
// of the sampled values in passing vs failing samples (and per top mode), used to narrow ranges.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ccsp/sampling_strategy.h"
#include "core/json.h"
#include "core/violation.h"

namespace ifl::ccsp {

// Quantiles interpolate linearly between order statistics (q = (n-1)p).
struct NumericSummary {
  std::int64_t count = 0;
  double min = 0.0, max = 0.0, mean = 0.0, stddev = 0.0;
  double q10 = 0.0, q25 = 0.0, q50 = 0.0, q75 = 0.0, q90 = 0.0;
};

// Values of one feature over a set of samples: numeric, or categorical counts.
struct ValueSummary {
  std::int64_t count = 0;
  std::optional<NumericSummary> numeric;           // numeric features with count > 0
  std::map<std::string, std::int64_t> categories;  // categorical features
};

NumericSummary SummariseNumbers(std::vector<double> values);

// One summarised feature: a parameter, or one component ("grasp.x", "grasp.yaw") of a pose.
struct ParameterSummary {
  std::string name;
  bool numeric = true;
  ValueSummary passing;  // counted feasible samples
  ValueSummary failing;  // counted samples with a violation or a program error
  // For each of the top-k modes, in rank order: the samples that showed it.
  std::vector<std::pair<std::string, ValueSummary>> by_mode;
};

// One constraint aggregated over steps: same action and same message at any step.
struct ConstraintCount {
  std::string action;  // empty for program errors
  std::string message;
  std::optional<ViolationKind> kind;
  std::int64_t count = 0;               // samples showing it (at any step)
  std::map<int, std::int64_t> by_step;  // step -> samples
};

struct CcspStatistics {
  std::int64_t samples = 0;  // counted samples (see CcspResult::samples_used)
  std::int64_t feasible = 0;
  std::int64_t violating = 0;
  std::int64_t program_errors = 0;
  std::int64_t empty_plans = 0;
  std::map<std::string, std::int64_t> by_kind;         // ViolationKind name -> samples showing it
  std::vector<ConstraintCount> constraints;            // ranked like modes (count desc, then text)
  std::map<int, std::int64_t> failing_step_histogram;  // first violating step -> samples
  std::vector<ParameterSummary> parameters;
};

Json ToJson(const NumericSummary& s);
Json ToJson(const ValueSummary& s);
Json ToJson(const ParameterSummary& s);
Json ToJson(const ConstraintCount& c);
Json ToJson(const CcspStatistics& s);

}  // namespace ifl::ccsp
