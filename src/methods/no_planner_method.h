// "InstructFlow w/o Planner Agent" (paper Table 2): no instruction graph. The code generator
// writes gen_plan/gen_domain from the goal and the state; after a failed check the constraint
// generator (unchanged) induces a diagnosis and symbolic constraints, which go straight into
// the code generator's repair prompt. docs/methods.md.
#pragma once

#include "methods/baseline_options.h"
#include "methods/method.h"

namespace ifl::methods {

class NoPlannerMethod final : public Method {
 public:
  explicit NoPlannerMethod(BaselineOptions options = {}) : options_(options) {}
  std::string_view Name() const override { return "instructflow-no-planner"; }
  Result<EpisodeOutcome> RunEpisode(const EpisodeSpec& spec, MethodServices& services) override;

 private:
  BaselineOptions options_;
};

}  // namespace ifl::methods
