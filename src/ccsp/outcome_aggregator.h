// Turns the counted sample outcomes (in sample-index order) into ranked violation modes and
// CcspStatistics. Pure and sequential, so its output depends only on the outcomes, never on
// which thread produced them.
#pragma once

#include <span>
#include <vector>

#include "ccsp/ccsp_statistics.h"
#include "ccsp/sample_outcome.h"
#include "ccsp/sampling_strategy.h"
#include "ccsp/violation_mode.h"

namespace ifl::ccsp {

struct Aggregate {
  std::vector<ViolationMode> modes;  // ranked (RanksBefore)
  CcspStatistics statistics;
};

// `outcomes[i]` is sample i; all must be evaluated. A sample counts once per distinct mode
// (two identical violations at one step are one occurrence). `top_k` modes get per-mode
// parameter summaries.
Aggregate AggregateOutcomes(std::span<const SampleOutcome> outcomes,
                            const std::vector<ParameterInfo>& parameters, int top_k);

}  // namespace ifl::ccsp
