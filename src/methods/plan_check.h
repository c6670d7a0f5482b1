// Checking one program against a task, shared by every method: load it in the sandbox, run
// CCSP over its domain in the twin, execute the feasible plan with full physics and run the
// task's goal check. On failure it also finds representative failing samples for the
// diagnostics and builds the model-facing feedback text.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agents/failure_diagnostics.h"
#include "ccsp/ccsp_options.h"
#include "ccsp/ccsp_result.h"
#include "core/error.h"
#include "domains/program_api.h"
#include "domains/task.h"
#include "program/python_program.h"
#include "sim/twin.h"

namespace ifl::methods {

struct PlanCheckOptions {
  std::int64_t budget = 1000;
  int threads = 1;
  int ground_batch = 8;
  std::uint64_t episode_seed = 0;
  std::uint64_t round = 0;
  int examples = 2;  // representative failing samples to look for (one per top mode)
  std::function<void(const ccsp::CcspProgress&)> on_progress;
};

enum class CheckOutcome { kSuccess, kProgramError, kInfeasible, kGoalNotMet };
std::string_view ToString(CheckOutcome outcome);

struct PlanCheck {
  CheckOutcome outcome = CheckOutcome::kProgramError;
  std::optional<program::ProgramError> program_error;  // load-time error
  std::optional<ccsp::CcspResult> ccsp;
  std::optional<sim::ExecutionResult> execution;
  std::optional<domains::GoalResult> goal;
  Plan executed_plan;      // the feasible plan, cut at the task's max_env_steps
  bool truncated = false;  // the plan was longer than max_env_steps
  std::vector<agents::FailureExample> examples;
  std::string feedback;  // empty on success
  program::ParameterDomain domain;
  double load_seconds = 0.0, ccsp_seconds = 0.0, execute_seconds = 0.0;

  agents::FailureKind failure_kind() const;
};

// `api` is the domain's program API for `scene` (e.g. blocks::MakeProgramApi(scene)).
PlanCheck CheckProgram(std::string_view code, const domains::Task& task, const sim::Scene& scene,
                       const domains::ProgramApi& api,
                       const std::shared_ptr<const sim::TwinModel>& model,
                       program::ProgramRuntime& runtime, const PlanCheckOptions& options);

Json ToJson(const PlanCheck& check);
Json ToJson(const program::ProgramError& error);

}  // namespace ifl::methods
