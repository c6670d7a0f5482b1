#include "methods/method_registry.h"

#include <fmt/core.h>

#include <cstdlib>

#include "ccsp/guided_strategy.h"
#include "methods/cap_method.h"
#include "methods/llm3_method.h"
#include "methods/no_constraints_method.h"
#include "methods/no_planner_method.h"
#include "methods/proc3s_method.h"

namespace ifl::methods {

BaselineOptions ToBaselineOptions(const MethodOptions& options) {
  const InstructFlowOptions& common = options.instructflow;
  BaselineOptions b;
  b.max_feedback_rounds = common.max_feedback_rounds;
  b.budget = common.budget;
  b.threads = common.threads;
  b.ground_batch = common.ground_batch;
  b.temperature = common.temperature;
  b.reasoning = common.reasoning;
  b.gaussian_max_relative_noise = options.gaussian_max_relative_noise;
  b.vision = common.vision;
  return b;
}

std::vector<std::string> MethodNames() {
  return {"instructflow",
          "instructflow-guided",
          "instructflow-no-planner",
          "instructflow-no-constraints",
          "proc3s",
          "llm3",
          "cap",
          "cap-gaussian"};
}

Result<std::unique_ptr<Method>> MakeMethod(std::string_view full_name,
                                           const MethodOptions& method_options) {
  // "NAME~sampler=S": the bench's method key when --sampler is not rejection.
  std::string_view name = full_name;
  MethodOptions options = method_options;
  // "NAME~vision" (last): the method with --vision.
  if (name.ends_with(kVisionSuffix)) {
    name.remove_suffix(kVisionSuffix.size());
    options.instructflow.vision = true;
  }
  if (options.instructflow.vision && name.find(kSamplerSuffix) == std::string_view::npos &&
      name != "instructflow" && name != "instructflow-guided" && name != "proc3s") {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("method \"{}\": --vision is for instructflow, "
                                 "instructflow-guided and proc3s (the paper's Table 5 comparison)",
                                 name));
  }
  if (const auto cut = name.find(kSamplerSuffix); cut != std::string_view::npos) {
    const std::string_view sampler = name.substr(cut + kSamplerSuffix.size());
    name = name.substr(0, cut);
    IFL_ASSIGN_OR_RETURN(options.instructflow.sampler, ccsp::ParseSampler(sampler));
    if (name != "instructflow" && name != "instructflow-guided") {
      return MakeError(
          ErrorCode::kInvalidArgument,
          fmt::format("method \"{}\": only the InstructFlow methods take a sampler", full_name));
    }
  }
  const BaselineOptions baseline = ToBaselineOptions(options);
  std::unique_ptr<Method> method;
  if (name == "instructflow") {
    method = std::make_unique<InstructFlowMethod>(options.instructflow);
  } else if (name == "instructflow-guided") {
    InstructFlowOptions guided = options.instructflow;
    guided.guided = true;
    if (guided.sampler == ccsp::StrategyKind::kRejection)
      guided.sampler = ccsp::StrategyKind::kGuided;
    method = std::make_unique<InstructFlowMethod>(guided);
  } else if (name == "instructflow-no-planner") {
    method = std::make_unique<NoPlannerMethod>(baseline);
  } else if (name == "instructflow-no-constraints") {
    method = std::make_unique<NoConstraintsMethod>(baseline);
  } else if (name == "proc3s") {
    method = std::make_unique<Proc3sMethod>(baseline);
  } else if (name == "llm3") {
    method = std::make_unique<Llm3Method>(baseline);
  } else if (name == "cap" || name == "cap-gaussian") {
    method = std::make_unique<CapMethod>(baseline, /*gaussian=*/name == "cap-gaussian");
  }
  if (method) return method;
  std::string known;
  for (const auto& n : MethodNames()) known += (known.empty() ? "" : ", ") + n;
  return MakeError(ErrorCode::kNotFound,
                   fmt::format("unknown method \"{}\" (available: {})", name, known));
}

std::string MethodKey(std::string_view method, ccsp::StrategyKind sampler) {
  const ccsp::StrategyKind default_sampler = method == "instructflow-guided"
                                                 ? ccsp::StrategyKind::kGuided
                                                 : ccsp::StrategyKind::kRejection;
  if (sampler == default_sampler) return std::string(method);
  return fmt::format("{}{}{}", method, kSamplerSuffix, ccsp::SamplerName(sampler));
}

std::vector<std::string> DataDirectories() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("IFL_DATA_DIR"); env != nullptr && *env != '\0') {
    dirs.emplace_back(env);
  }
  dirs.emplace_back("data");
  dirs.emplace_back(IFL_SOURCE_DIR
                    "/data");  // (a runtime concatenation trips GCC 12's -Warray-bounds)
  return dirs;
}

}  // namespace ifl::methods
