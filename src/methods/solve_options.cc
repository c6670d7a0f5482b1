#include "methods/solve_options.h"

#include <fmt/core.h>

#include "ccsp/guided_strategy.h"
#include "constraints/evaluator.h"
#include "methods/constraint_evidence.h"

namespace ifl::methods {

Result<ccsp::CcspOptions> MakeSolveOptions(const ccsp::TaskProblem& problem,
                                           const SolveRequest& request) {
  ccsp::CcspOptions options;
  auto sampler = ccsp::ParseSampler(request.sampler);
  if (!sampler) {
    return MakeError(ErrorCode::kInvalidArgument,
                     request.sampler_option + ": " + sampler.error().message);
  }
  options.strategy = *sampler;
  for (std::size_t i = 0; i < request.constraints.size(); ++i) {
    IFL_ASSIGN_OR_RETURN(auto formula, constraints::ParseFormula(
                                           request.constraints[i],
                                           fmt::format("{}[{}]", request.constraint_option, i)));
    options.guidance.constraints.push_back(std::move(formula));
  }
  if (!request.constraints.empty() && options.strategy == ccsp::StrategyKind::kRejection) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("{}: only with {} guided or cem", request.constraint_option,
                                 request.sampler_option));
  }
  options.guidance.initial = InitialView(problem.instance());
  options.guidance.robot = RobotOf(problem.instance());
  options.budget = request.budget > 0 ? request.budget : problem.DefaultBudget();
  options.threads = request.threads;
  options.episode_seed = request.seed;
  options.top_k = request.top_k;
  options.ground_batch = request.batch;
  return options;
}

}  // namespace ifl::methods
