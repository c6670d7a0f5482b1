#include "ccsp/rejection_strategy.h"

#include <variant>

#include "ccsp/parameter_sampling.h"
#include "core/check.h"
#include "core/rng.h"

namespace ifl::ccsp {

RejectionStrategy::RejectionStrategy(program::ParameterDomain domain) : domain_(std::move(domain)) {
  for (const program::ParameterSpec& spec : domain_) {
    ValueShape shape = ValueShape::kNumber;
    if (std::holds_alternative<program::DiscreteSampler>(spec.sampler))
      shape = ValueShape::kCategory;
    if (std::holds_alternative<program::GraspSampler>(spec.sampler)) shape = ValueShape::kPose;
    parameters_.push_back({spec.name, shape});
  }
  needs_grasp_source_ = NeedsGraspSource(domain_);
}

std::vector<Proposal> RejectionStrategy::Propose(std::int64_t first, std::int64_t count,
                                                 const SeedBase& seeds, program::Grounder* grounder,
                                                 sim::GraspSource* grasps) const {
  IFL_CHECK(grounder != nullptr, "the rejection strategy needs a grounder");
  IFL_CHECK(grasps != nullptr || !needs_grasp_source_,
            "GraspSampler(object) parameters need a grasp source");
  IFL_CHECK(count > 0);
  std::vector<program::ParameterVector> params;
  std::vector<std::vector<GraspDrawFailure>> failures;
  failures.reserve(static_cast<std::size_t>(count));
  std::vector<std::uint64_t> call_seeds;
  params.reserve(static_cast<std::size_t>(count));
  call_seeds.reserve(static_cast<std::size_t>(count));
  for (std::int64_t i = first; i < first + count; ++i) {
    Rng rng = Rng::Derive({seeds.episode_seed, seeds.round, static_cast<std::uint64_t>(i)});
    call_seeds.push_back(rng.NextU64());
    DrawnParameters drawn = DrawParameters(domain_, rng, grasps);
    params.push_back(std::move(drawn.values));
    failures.push_back(std::move(drawn.grasp_failures));
  }
  std::vector<Result<Plan>> plans;
  if (count == 1) {
    plans.push_back(grounder->Ground(params[0], call_seeds[0]));
  } else {
    plans = grounder->GroundBatch(params, call_seeds);
  }
  IFL_CHECK(plans.size() == params.size(), "GroundBatch returned {} plans for {} inputs",
            plans.size(), params.size());
  std::vector<Proposal> out;
  out.reserve(params.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    out.push_back(Proposal{std::move(params[i]), std::move(plans[i]), std::move(failures[i])});
  }
  return out;
}

}  // namespace ifl::ccsp
