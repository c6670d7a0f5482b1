// The outcome of one CCSP run: the lowest-index feasible plan with its parameters, or the
// ranked violation modes; the statistics; timings; and the feedback text for the model.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ccsp/ccsp_statistics.h"
#include "ccsp/sample_outcome.h"
#include "ccsp/sampling_strategy.h"
#include "ccsp/violation_mode.h"
#include "core/action.h"
#include "core/json.h"

namespace ifl::ccsp {

// Wall-clock figures: the only part of a result that depends on the machine and on the
// thread count (samples_evaluated may include samples above the solution that were
// discarded).
struct CcspTiming {
  double total_seconds = 0.0;
  double ground_seconds = 0.0;    // summed over workers: sampling values + gen_plan
  double simulate_seconds = 0.0;  // summed over workers: reset + steps
  int threads = 1;
  std::int64_t samples_evaluated = 0;
  std::int64_t batches = 0;  // claims (grounding round trips) over all workers
};

struct CcspResult {
  std::string strategy;
  std::int64_t budget = 0;
  bool feasible = false;
  // Counted samples. With stop_at_first_feasible: on success exactly samples 0..k where k is
  // the solution index (samples_used = k + 1); on failure all samples 0..budget-1. Without
  // it, always the full budget. Every count and statistic covers exactly these samples.
  std::int64_t samples_used = 0;
  std::optional<std::int64_t> solution_index;
  Plan plan;                        // the feasible plan (empty on failure)
  program::ParameterVector values;  // its parameter values
  std::vector<ParameterInfo> parameters;
  std::vector<ViolationMode> modes;  // ranked; also on success (the failures before k)
  CcspStatistics statistics;
  CcspTiming timing;
  // Why the round stopped before its budget without a feasible plan (a run of timeouts, the
  // round's wall-clock budget), as a model-readable paragraph; empty when it did not.
  std::string stopped;
  // Guided and CEM: pre-physics rejections (draws never simulated) over the counted samples,
  // the narrowing applied ({"narrowed": [...], "ignored": [...], "checks": [...]}), and the
  // CEM generations run.
  std::int64_t redraws = 0;
  Json guidance;
  int generations = 0;
  // With CcspOptions::keep_samples: samples 0 .. samples_used-1, plans included (not in JSON).
  std::vector<SampleOutcome> samples;

  // The model-facing feedback: empty on success, else `stopped` (when set) followed by
  // FeedbackText(modes, options).
  std::string Feedback(const FeedbackOptions& options = {}) const;
};

// Everything except "timing" is identical for any thread count.
Json ToJson(const CcspResult& result);
Json ToJson(const CcspTiming& timing);

}  // namespace ifl::ccsp
