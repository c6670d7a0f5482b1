// The record of one evaluated CCSP sample, as the solver's workers produce it and the
// aggregator turns into modes and statistics.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/action.h"
#include "core/violation.h"
#include "program/parameter_domain.h"

namespace ifl::ccsp {

enum class SampleStatus {
  kNotEvaluated,  // skipped: a lower-index sample was already feasible
  kFeasible,
  kViolation,     // the twin reported violations at `failing_step`
  kProgramError,  // grounding failed; `error` holds the text
  kEmptyPlan,
};

struct SampleOutcome {
  SampleStatus status = SampleStatus::kNotEvaluated;
  program::ParameterVector values;
  int failing_step = -1;
  std::string failing_action;
  std::vector<Violation> violations;  // of the first violating step only
  std::string error;                  // program error: the full feedback text
  Plan plan;                          // kept only for feasible samples (or with keep_samples)
  int redraws = 0;                    // pre-physics rejections before this sample (guided)
};

}  // namespace ifl::ccsp
