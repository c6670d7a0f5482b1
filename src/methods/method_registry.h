// Methods by name, for the CLI's --method and the benchmark: InstructFlow, its two ablations
// of the paper's Table 2 (instructflow-no-planner, instructflow-no-constraints) and the
// baselines of Table 1 (proc3s, llm3, cap, cap-gaussian); docs/methods.md.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "methods/baseline_options.h"
#include "methods/instructflow_method.h"
#include "methods/method.h"

namespace ifl::methods {

// Options every method understands; a method ignores what does not apply to it. The
// InstructFlow options double as the common settings of every method (feedback rounds, CCSP
// budget, threads, grounding batch, temperature, reasoning mode).
struct MethodOptions {
  InstructFlowOptions instructflow;
  double gaussian_max_relative_noise = 0.25;  // cap-gaussian (ccsp/gaussian_strategy.h)
};

// The baselines' and ablations' options taken from `options`.
BaselineOptions ToBaselineOptions(const MethodOptions& options);

// The eight names, InstructFlow first (then instructflow-guided, issue 18).
std::vector<std::string> MethodNames();
// An unknown name is an error listing the available ones.
Result<std::unique_ptr<Method>> MakeMethod(std::string_view name, const MethodOptions& options);

// The method's name in a store key with a non-default sampler: "instructflow~sampler=guided"
// (MakeMethod accepts it); the method's default sampler (rejection; guided for
// instructflow-guided) keeps the plain name, so existing stores keep their keys. Equal to the
// method's Name() and so to its record's "method".
inline constexpr std::string_view kSamplerSuffix = "~sampler=";
std::string MethodKey(std::string_view method, ccsp::StrategyKind sampler);

// Where shipped data lives (data/transcripts/...): $IFL_DATA_DIR, ./data, the source tree.
std::vector<std::string> DataDirectories();

}  // namespace ifl::methods
