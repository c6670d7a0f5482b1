// Code-as-Policies (protocol §1.8): one model call for one function gen_plan(initial), run
// once in the sandbox; the plan is executed and goal-checked with no simulation check and no
// feedback. cap-gaussian (§1.9) first looks for a feasible plan on the twin by perturbing the
// plan's numeric parameters with growing Gaussian noise (ccsp::GaussianStrategy); the first
// feasible perturbed plan is executed, otherwise the original one. docs/methods.md.
#pragma once

#include "methods/baseline_options.h"
#include "methods/method.h"

namespace ifl::methods {

class CapMethod final : public Method {
 public:
  CapMethod(BaselineOptions options, bool gaussian) : options_(options), gaussian_(gaussian) {}
  std::string_view Name() const override { return gaussian_ ? "cap-gaussian" : "cap"; }
  Result<EpisodeOutcome> RunEpisode(const EpisodeSpec& spec, MethodServices& services) override;

 private:
  BaselineOptions options_;
  bool gaussian_ = false;
};

}  // namespace ifl::methods
