// Constraint-guided sampling (issue 18, docs/ccsp.md "Guided sampling"): the program's domain
// narrowed by the interval constraints on its parameters (widened to keep the passing samples
// it was fitted to), and a pre-physics check that redraws a sample whose grounded plan violates
// a state or plan constraint (evaluated on ReadPlan's predicted state). With a fitted
// distribution it is one generation of the cross-entropy method (SolveCcsp with kCem).
// Deterministic: every draw of sample i is a function of (episode seed, round, i, redraw).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ccsp/ccsp_options.h"
#include "ccsp/sample_outcome.h"
#include "ccsp/sampling_strategy.h"

namespace ifl::ccsp {

// "rejection", "guided", "cem" (--sampler); an error lists them.
Result<StrategyKind> ParseSampler(std::string_view name);
std::string_view SamplerName(StrategyKind kind);

struct Narrowing {
  std::string parameter;
  double from_min = 0.0, from_max = 0.0;  // the program's range (continuous) or choices (discrete)
  double to_min = 0.0, to_max = 0.0;
  std::string constraint;  // the bounding atom and its location
};

struct GuidedDomain {
  program::ParameterDomain domain;  // narrowed
  std::vector<Narrowing> narrowed;
  std::vector<std::string> ignored;  // bounds that could not be applied, and why
  // What the pre-physics check evaluates: the atoms that did not become bounds.
  std::vector<constraints::Formula> checks;
};

GuidedDomain NarrowDomain(const program::ParameterDomain& domain, const GuidanceOptions& guidance);

// A CEM generation's sampling distribution: per parameter, a Gaussian (continuous, truncated to
// the narrowed range) or choice weights (discrete); parameters without one are drawn uniformly.
struct FittedParameter {
  std::optional<std::pair<double, double>> gaussian;  // mean, stddev
  std::vector<double> weights;                        // discrete: one per choice
};
using Fitted = std::vector<FittedParameter>;  // one per domain entry

// Fits the elite (the best `elite_fraction` of `outcomes` by feasibility, then how far the plan
// got (failing step), then sample index) of one generation. Stddev floor: 2% of the range.
Fitted FitElites(const program::ParameterDomain& domain, const std::vector<SampleOutcome>& outcomes,
                 double elite_fraction);
// A distribution seeded from passing values (CEM's first generation when keep is not empty).
Fitted FitValues(const program::ParameterDomain& domain,
                 const std::vector<program::ParameterVector>& values);

class GuidedStrategy final : public SamplingStrategy {
 public:
  // `domain` must have passed ValidateDomain. Sample i of this strategy is global sample
  // i + index_offset (CEM generations).
  GuidedStrategy(const program::ParameterDomain& domain, const GuidanceOptions& guidance,
                 std::optional<Fitted> fitted = std::nullopt, std::int64_t index_offset = 0);

  std::string_view name() const override { return fitted_ ? "cem" : "guided"; }
  const std::vector<ParameterInfo>& parameters() const override { return parameters_; }
  bool needs_grounder() const override { return true; }
  bool needs_grasp_source() const override { return needs_grasp_source_; }
  const GuidedDomain& guided() const { return guided_; }

  // Sample i, redraw r: rng = Rng::Derive({episode_seed, round, i}) for r = 0 (the rejection
  // sampler's stream) and Rng::Derive({episode_seed, round, i, r}) after; call_seed =
  // rng.NextU64(); values from the narrowed domain (a fitted parameter from its own sub-stream
  // Rng::Derive({call_seed, kCemStreamTag, parameter})). A grounded plan that a check makes
  // false is redrawn, at most max_redraws times.
  std::vector<Proposal> Propose(std::int64_t first, std::int64_t count, const SeedBase& seeds,
                                program::Grounder* grounder,
                                sim::GraspSource* grasps) const override;

  // Whether the pre-physics checks reject `plan` drawn with `values`.
  bool Rejects(const program::ParameterVector& values, const Plan& plan) const;

 private:
  program::ParameterVector Draw(Rng& rng, std::uint64_t call_seed, sim::GraspSource* grasps,
                                std::vector<GraspDrawFailure>& failures) const;

  GuidedDomain guided_;
  constraints::WorldView initial_;
  std::map<std::string, std::string> roles_;
  std::shared_ptr<const constraints::RobotQueries> robot_;
  int max_redraws_ = 0;
  std::optional<Fitted> fitted_;
  std::int64_t index_offset_ = 0;
  std::vector<ParameterInfo> parameters_;
  bool needs_grasp_source_ = false;
};

inline constexpr std::uint64_t kCemStreamTag = 0x63656d;  // "cem"

}  // namespace ifl::ccsp
