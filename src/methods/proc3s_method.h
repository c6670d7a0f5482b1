// PRoC3S (protocol §1.6, the paper's main baseline): one chat in which the model writes
// gen_plan/gen_domain; CCSP rejection sampling checks it; the top-2 violation modes, the
// traceback or (the paper's corrected protocol) a failed goal check of the executed plan are
// fed back, for at most `max_feedback_rounds` rounds. docs/methods.md.
#pragma once

#include "methods/baseline_options.h"
#include "methods/method.h"

namespace ifl::methods {

class Proc3sMethod final : public Method {
 public:
  explicit Proc3sMethod(BaselineOptions options = {}) : options_(options) {}
  std::string_view Name() const override { return options_.vision ? "proc3s~vision" : "proc3s"; }
  Result<EpisodeOutcome> RunEpisode(const EpisodeSpec& spec, MethodServices& services) override;

 private:
  BaselineOptions options_;
};

}  // namespace ifl::methods
