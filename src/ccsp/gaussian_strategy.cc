#include "ccsp/gaussian_strategy.h"

#include <fmt/format.h>

#include <variant>

#include "core/check.h"
#include "core/rng.h"

namespace ifl::ccsp {

GaussianStrategy::GaussianStrategy(Plan base_plan, GaussianOptions options, std::int64_t budget)
    : base_plan_(std::move(base_plan)), options_(options), budget_(budget) {
  IFL_CHECK(budget_ > 0);
  IFL_CHECK(options_.max_relative_noise >= 0.0 && options_.length_scale >= 0.0 &&
            options_.angle_scale >= 0.0);
  for (std::size_t s = 0; s < base_plan_.size(); ++s) {
    const Action& a = base_plan_[s];
    for (std::size_t j = 0; j < a.params.size(); ++j) {
      ValueShape shape = ValueShape::kNumber;
      if (std::holds_alternative<std::string>(a.params[j])) shape = ValueShape::kCategory;
      if (std::holds_alternative<Pose>(a.params[j])) shape = ValueShape::kPose;
      parameters_.push_back({fmt::format("step{}.{}[{}]", s, a.name, j), shape});
    }
  }
}

double GaussianStrategy::Ramp(std::int64_t index) const {
  if (options_.include_unperturbed) {
    if (budget_ == 1) return 0.0;
    return static_cast<double>(index) / static_cast<double>(budget_ - 1);
  }
  return static_cast<double>(index + 1) / static_cast<double>(budget_);
}

double GaussianStrategy::LengthSigma(std::int64_t index) const {
  return options_.max_relative_noise * options_.length_scale * Ramp(index);
}

double GaussianStrategy::AngleSigma(std::int64_t index) const {
  return options_.max_relative_noise * options_.angle_scale * Ramp(index);
}

std::vector<Proposal> GaussianStrategy::Propose(std::int64_t first, std::int64_t count,
                                                const SeedBase& seeds,
                                                program::Grounder* /*grounder*/,
                                                sim::GraspSource* /*grasps*/) const {
  std::vector<Proposal> out;
  out.reserve(static_cast<std::size_t>(count));
  for (std::int64_t i = first; i < first + count; ++i) {
    Rng rng = Rng::Derive({seeds.episode_seed, seeds.round, static_cast<std::uint64_t>(i)});
    const double sl = LengthSigma(i);
    const double sa = AngleSigma(i);
    Plan plan = base_plan_;
    program::ParameterVector values;
    values.reserve(parameters_.size());
    for (Action& a : plan) {
      for (ActionParam& p : a.params) {
        if (double* d = std::get_if<double>(&p)) {
          *d += rng.Normal(0.0, sl);
        } else if (Pose* pose = std::get_if<Pose>(&p)) {
          for (int k = 0; k < 3; ++k) pose->position[k] += rng.Normal(0.0, sl);
          const double dyaw = rng.Normal(0.0, sa);
          // yaw about the world z axis keeps roll and pitch of the frame unchanged
          pose->orientation =
              (Quat(Eigen::AngleAxisd(dyaw, Vec3::UnitZ())) * pose->orientation).normalized();
        }
        values.push_back(p);
      }
    }
    out.push_back(Proposal{std::move(values), Result<Plan>(std::move(plan))});
  }
  return out;
}

}  // namespace ifl::ccsp
