// The Gaussian-noise resampler of the baselines (LLM^3 "gaussian_blur", CaP-gaussian;
// protocol §1.9), rebuilt without the bugs listed in §7 item 7: the noise is relative to a
// documented domain length scale, every numeric parameter (numbers and pose positions/yaw) is
// perturbed, and the zero-noise replay of the original plan is an explicit option.
#pragma once

#include <cstdint>
#include <numbers>

#include "ccsp/sampling_strategy.h"

namespace ifl::ccsp {

// Length scales of the benchmark domains: the Raven table is 0.6 m wide, the canvas 100 units.
inline constexpr double kRavenLengthScale = 0.6;
inline constexpr double kDrawingLengthScale = 100.0;

struct GaussianOptions {
  // Sample i of a budget B has standard deviation
  //   sigma_len(i) = max_relative_noise * length_scale * ramp(i)   (numbers, pose x/y/z)
  //   sigma_ang(i) = max_relative_noise * angle_scale  * ramp(i)   (pose yaw)
  // with ramp(i) = (i + 1) / B, so the noise grows linearly and reaches its maximum on the
  // last sample. With include_unperturbed, sample 0 replays the plan unchanged and
  // ramp(i) = i / (B - 1) for the others (the protocol's behaviour, where attempt 0 replays).
  double max_relative_noise = 0.25;
  double length_scale = kRavenLengthScale;
  double angle_scale = std::numbers::pi;
  bool include_unperturbed = false;
};

class GaussianStrategy final : public SamplingStrategy {
 public:
  GaussianStrategy(Plan base_plan, GaussianOptions options, std::int64_t budget);

  std::string_view name() const override { return "gaussian"; }
  // One entry per action parameter, named "step<i>.<action>[<j>]"; strings are categories
  // (never perturbed), poses are perturbed in position and yaw (roll and pitch stay, so a
  // top-down grasp stays top-down).
  const std::vector<ParameterInfo>& parameters() const override { return parameters_; }
  bool needs_grounder() const override { return false; }

  // Sample i: rng = Rng::Derive({episode_seed, round, i}); noise is drawn in plan order.
  std::vector<Proposal> Propose(std::int64_t first, std::int64_t count, const SeedBase& seeds,
                                program::Grounder* grounder,
                                sim::GraspSource* grasps) const override;

  double LengthSigma(std::int64_t index) const;
  double AngleSigma(std::int64_t index) const;

 private:
  double Ramp(std::int64_t index) const;

  Plan base_plan_;
  GaussianOptions options_;
  std::int64_t budget_;
  std::vector<ParameterInfo> parameters_;
};

}  // namespace ifl::ccsp
