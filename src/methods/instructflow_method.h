// InstructFlow (paper §3): round 0 constructs the instruction graph, generates the program
// and checks it (CCSP, execution, goal check); every failure goes to the Constraint
// Generator, whose constraint drives the planner's revision and the code generator's
// localized repair, for at most `max_feedback_rounds` feedback rounds.
#pragma once

#include <cstdint>
#include <string>

#include "agents/planner.h"
#include "ccsp/ccsp_options.h"
#include "methods/method.h"

namespace ifl::methods {

struct InstructFlowOptions {
  int max_feedback_rounds = 5;
  agents::ReasoningMode reasoning = agents::ReasoningMode::kComputed;
  std::int64_t budget = 0;  // CCSP samples per round; 0: the task's paper budget
  int threads = 1;          // CCSP workers (results do not depend on it)
  int ground_batch = 0;     // 0: adaptive (ccsp/batch_sizer.h); results do not depend on it
  double temperature = 0.0;
  // How CCSP samples (--sampler): rejection (the paper), guided or cem; guided and cem use the
  // constraints induced so far that the evidence did not contradict (docs/constraints.md).
  ccsp::StrategyKind sampler = ccsp::StrategyKind::kRejection;
  // instructflow-guided: also give the planner the evidence check (the paper's InstructFlow
  // prompts stay as they were, so that its recorded transcripts replay).
  bool guided = false;
  // --vision (Table 5): the planner's first prompt carries pictures of the initial scene.
  bool vision = false;
};

class InstructFlowMethod final : public Method {
 public:
  explicit InstructFlowMethod(InstructFlowOptions options = {});
  // "instructflow" or "instructflow-guided", with "~sampler=S" when the sampler is not the
  // method's default (rejection; guided for instructflow-guided), then "~vision" with
  // --vision: the store key's method.
  std::string_view Name() const override { return name_; }
  Result<EpisodeOutcome> RunEpisode(const EpisodeSpec& spec, MethodServices& services) override;

 private:
  InstructFlowOptions options_;
  std::string name_;
};

}  // namespace ifl::methods
