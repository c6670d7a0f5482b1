// The CCSP solver: runs a sampling strategy over a budget of samples on N worker threads,
// each with its own simulator (twin state) and grounder (runtime worker), and returns the
// lowest-index feasible plan or the ranked failure modes. Results are identical for any
// thread count: see docs/ccsp.md for the claiming and counting rules.
#pragma once

#include <functional>
#include <memory>
#include <optional>

#include "ccsp/ccsp_options.h"
#include "ccsp/ccsp_result.h"
#include "ccsp/sample_outcome.h"
#include "ccsp/sampling_strategy.h"
#include "core/error.h"
#include "program/grounder.h"
#include "sim/simulator.h"

namespace ifl::ccsp {

using GrounderFactory = std::function<std::unique_ptr<program::Grounder>()>;
using SimulatorFactory = std::function<std::unique_ptr<sim::PlanSimulator>()>;

struct CcspProblem {
  // Called once per worker thread, on the calling thread, before the workers start.
  SimulatorFactory make_simulator;
  // Needed by the rejection strategy (one runtime worker per thread).
  GrounderFactory make_grounder;
  // The plan the Gaussian strategy perturbs.
  std::optional<Plan> base_plan;
};

// Builds the strategy named by options.strategy and runs it. Errors: bad options, a missing
// factory or base plan, an invalid domain (located at "gen_domain[<name>]"), grounders whose
// domains disagree.
Result<CcspResult> SolveCcsp(const CcspProblem& problem, const CcspOptions& options);

// Runs an already-built strategy. `make_grounder` may be empty when the strategy does not
// need one.
Result<CcspResult> RunStrategy(const SamplingStrategy& strategy, const CcspProblem& problem,
                               const CcspOptions& options);

// One sample on one simulator: Reset, then Step until the first step with violations.
// Exposed for tests and for replaying a stored solution.
SampleOutcome EvaluatePlan(sim::PlanSimulator& simulator, Plan plan, bool reject_empty_plans);

}  // namespace ifl::ccsp
