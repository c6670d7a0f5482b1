// Methods by name, for the CLI's --method: "instructflow" now; the baselines and ablations of
// issue 7 (proc3s, llm3, cap, cap-gaussian, instructflow-no-planner,
// instructflow-no-constraints) register here as they are implemented.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "methods/instructflow_method.h"
#include "methods/method.h"

namespace ifl::methods {

// Options every method understands; a method ignores what does not apply to it.
struct MethodOptions {
  InstructFlowOptions instructflow;
};

std::vector<std::string> MethodNames();
// An unknown or not yet implemented name is an error listing the available ones.
Result<std::unique_ptr<Method>> MakeMethod(std::string_view name, const MethodOptions& options);

// Where shipped data lives (data/transcripts/...): $IFL_DATA_DIR, ./data, the source tree.
std::vector<std::string> DataDirectories();

}  // namespace ifl::methods
