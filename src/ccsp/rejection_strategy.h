// PRoC3S rejection sampling (protocol §1.5): every sample draws a fresh parameter vector from
// the program's domain with its own Rng and grounds it through gen_plan.
#pragma once

#include "ccsp/sampling_strategy.h"

namespace ifl::ccsp {

class RejectionStrategy final : public SamplingStrategy {
 public:
  // `domain` must have passed ValidateDomain.
  explicit RejectionStrategy(program::ParameterDomain domain);

  std::string_view name() const override { return "rejection"; }
  const std::vector<ParameterInfo>& parameters() const override { return parameters_; }
  bool needs_grounder() const override { return true; }
  bool needs_grasp_source() const override { return needs_grasp_source_; }

  // Sample i: rng = Rng::Derive({episode_seed, round, i}); call_seed = rng.NextU64() (seeds
  // any `.sample()` inside gen_plan); then DrawParameters(domain, rng, grasps). A batch goes
  // to the grounder in one GroundBatch call.
  std::vector<Proposal> Propose(std::int64_t first, std::int64_t count, const SeedBase& seeds,
                                program::Grounder* grounder,
                                sim::GraspSource* grasps) const override;

 private:
  program::ParameterDomain domain_;
  std::vector<ParameterInfo> parameters_;
  bool needs_grasp_source_ = false;
};

}  // namespace ifl::ccsp
