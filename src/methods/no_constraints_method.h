// "InstructFlow w/o Constraint agent" (paper Table 2): the planner builds the instruction
// graph and the code generator writes and repairs the program as in InstructFlow, but no
// constraint is induced: the check's raw feedback goes straight into the planner's revision.
// docs/methods.md.
#pragma once

#include "methods/baseline_options.h"
#include "methods/method.h"

namespace ifl::methods {

class NoConstraintsMethod final : public Method {
 public:
  explicit NoConstraintsMethod(BaselineOptions options = {}) : options_(options) {}
  std::string_view Name() const override { return "instructflow-no-constraints"; }
  Result<EpisodeOutcome> RunEpisode(const EpisodeSpec& spec, MethodServices& services) override;

 private:
  BaselineOptions options_;
};

}  // namespace ifl::methods
