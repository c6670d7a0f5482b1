// Options shared by the baselines and the ablations (PRoC3S, LLM³, CaP, InstructFlow without
// the planner or the constraint agent): the feedback budget, the CCSP budget and threads, the
// model temperature, and the Gaussian resampler of cap-gaussian.
#pragma once

#include <cstdint>
#include <string_view>

#include "agents/planner.h"

namespace ifl::methods {

struct BaselineOptions {
  int max_feedback_rounds = 5;  // the paper's limit; CaP ignores it (no feedback)
  std::int64_t budget = 0;      // CCSP (or Gaussian) samples per round; 0: the task's paper budget
  int threads = 1;              // CCSP workers (results do not depend on it)
  int ground_batch = 0;         // 0: adaptive (ccsp/batch_sizer.h); results do not depend on it
  double temperature = 0.0;
  // instructflow-no-constraints: how spatial-relation and density nodes get their outputs.
  agents::ReasoningMode reasoning = agents::ReasoningMode::kComputed;
  // cap-gaussian: the largest noise as a fraction of the domain's length scale (the table
  // width, the canvas size; ccsp/gaussian_strategy.h). Sample 0 replays the plan unchanged.
  double gaussian_max_relative_noise = 0.25;
  // PRoC3S --vision (Table 5): its first prompt carries pictures of the initial scene.
  bool vision = false;
};

// The suffix of a method's name run with --vision: "instructflow~vision", "proc3s~vision".
inline constexpr std::string_view kVisionSuffix = "~vision";

}  // namespace ifl::methods
