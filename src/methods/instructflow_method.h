// InstructFlow (paper §3): round 0 constructs the instruction graph, generates the program
// and checks it (CCSP, execution, goal check); every failure goes to the Constraint
// Generator, whose constraint drives the planner's revision and the code generator's
// localized repair, for at most `max_feedback_rounds` feedback rounds.
#pragma once

#include <cstdint>

#include "agents/planner.h"
#include "methods/method.h"

namespace ifl::methods {

struct InstructFlowOptions {
  int max_feedback_rounds = 5;
  agents::ReasoningMode reasoning = agents::ReasoningMode::kComputed;
  std::int64_t budget = 0;  // CCSP samples per round; 0: the task's paper budget
  int threads = 1;          // CCSP workers (results do not depend on it)
  int ground_batch = 8;
  double temperature = 0.0;
};

class InstructFlowMethod final : public Method {
 public:
  explicit InstructFlowMethod(InstructFlowOptions options = {}) : options_(options) {}
  std::string_view Name() const override { return "instructflow"; }
  Result<EpisodeOutcome> RunEpisode(const EpisodeSpec& spec, MethodServices& services) override;

 private:
  InstructFlowOptions options_;
};

}  // namespace ifl::methods
