// Options of a CCSP run: strategy, budget, threads, seeds, batching, feedback and progress.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ccsp/gaussian_strategy.h"
#include "constraints/evaluator.h"
#include "constraints/world_view.h"
#include "program/parameter_domain.h"

namespace ifl::ccsp {

// The paper's budgets (§ Execution Details): 1000 samples, 10000 for drawing tasks.
inline constexpr std::int64_t kDefaultBudget = 1000;
inline constexpr std::int64_t kDrawingBudget = 10000;

enum class StrategyKind {
  kRejection,  // sample the program's domain, ground, simulate (PRoC3S / InstructFlow)
  kGaussian,   // perturb a fixed plan with growing Gaussian noise (LLM^3, CaP baselines)
  kGuided,     // rejection sampling in the domain narrowed by constraints, pre-physics checks
  kCem,        // kGuided plus cross-entropy generations fitted to the best samples
};

// The constraints that guide kGuided and kCem (ccsp/guided_strategy.h, docs/ccsp.md).
struct GuidanceOptions {
  std::vector<constraints::Formula> constraints;  // induced constraints (or fixtures)
  constraints::WorldView initial;  // the observed initial state, for the pre-physics check
  std::map<std::string, std::string> roles;  // ?role -> object; unbound roles are quantified
  // The robot's reach for Reachable (ccsp/ur5e_reach.h on tabletop tasks; null: not checkable).
  std::shared_ptr<const constraints::RobotQueries> robot;
  // Passing samples' values the narrowed domain must keep (widened to include them).
  std::vector<program::ParameterVector> keep;
  std::vector<std::string> keep_names;  // keep's parameter names; keep is ignored unless they
                                        // equal the domain's (empty: the sizes must match)
  int max_redraws = 16;  // pre-physics redraws per sample before it is simulated anyway
  // CEM: samples per generation (0: clamp(budget / 8, 16, 128)) and the elite share.
  std::int64_t cem_generation = 0;
  double cem_elite_fraction = 0.1;
};

// Reported while a run progresses. `completed` counts evaluated samples (monotonic);
// `feasible_found` says whether some sample already passed (the final answer may still be a
// lower-index sample that is not finished yet).
struct CcspProgress {
  std::int64_t completed = 0;
  std::int64_t budget = 0;
  bool feasible_found = false;
  bool finished = false;  // the last call of a run
};

struct CcspOptions {
  StrategyKind strategy = StrategyKind::kRejection;
  std::int64_t budget = kDefaultBudget;
  // Worker threads, each with its own simulator and grounder. Results do not depend on it.
  int threads = 1;
  std::uint64_t episode_seed = 0;
  std::uint64_t round = 0;  // feedback round: a new round samples fresh values
  // Samples a worker claims and grounds together (one GroundBatch round trip); 0 (the
  // default): adaptive, from the measured grounding and simulation costs (ccsp/batch_sizer.h).
  // Results do not depend on it.
  int ground_batch = 0;
  // Stop at the lowest-index feasible sample (PRoC3S). When false the whole budget runs and
  // the statistics compare many passing samples with the failing ones; the returned plan is
  // still the lowest-index feasible one.
  bool stop_at_first_feasible = true;
  // Keep every counted sample (values, status, and the grounded plan of failing samples too)
  // in CcspResult::samples, for the constraint evidence check.
  bool keep_samples = false;
  // An empty plan is a failure mode, not a success (§7 item 5).
  bool reject_empty_plans = true;
  // Modes in the feedback text and modes with per-mode parameter summaries.
  int top_k = 2;
  GaussianOptions gaussian;
  // A round stops early, as one program error (CcspResult::stopped), when gen_plan timed out
  // (or ran out of memory) on this many consecutive samples (by sample index, so the stop does
  // not depend on the thread count); 0 never stops. A looping gen_plan otherwise costs the
  // per-call timeout on every sample of the budget.
  int max_consecutive_timeouts = 3;
  // Wall-clock budget of the round in seconds (0: none). When it runs out no further sample is
  // started; if no counted sample was feasible the round stops as one program error. This is
  // the one machine-dependent stop: it only ends rounds that would otherwise run for hours.
  double round_seconds = 900.0;
  GuidanceOptions guidance;
  // Called every `progress_every` completed samples (0: about 100 calls per run) and once at
  // the end, serialised under a lock, from worker threads. It only observes: nothing it does
  // can change which samples are counted.
  std::function<void(const CcspProgress&)> on_progress;
  std::int64_t progress_every = 0;
};

}  // namespace ifl::ccsp
