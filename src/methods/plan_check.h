// Checking one program against a task instance of any domain, shared by every method: load it
// in the sandbox, run CCSP over its domain in the instance's simulators, execute the feasible
// plan (blocks/YCB: full physics; drawing: the canvas) and run the task's goal check. On
// failure it also finds representative failing samples for the diagnostics and builds the
// model-facing feedback text.
#pragma once

#include <chrono>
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
#include "domains/task_instance.h"
#include "program/python_program.h"

namespace ifl::methods {

// Seconds of the steady clock since `t0` (the record's timings).
double SecondsSince(std::chrono::steady_clock::time_point t0);

struct PlanCheckOptions {
  std::int64_t budget = 1000;
  int threads = 1;
  int ground_batch = 0;  // 0: adaptive (ccsp/batch_sizer.h); results do not depend on it
  std::uint64_t episode_seed = 0;
  std::uint64_t round = 0;
  int examples = 2;  // representative failing samples to look for (one per top mode)
  ccsp::StrategyKind strategy = ccsp::StrategyKind::kRejection;
  ccsp::GuidanceOptions guidance;  // guided and CEM strategies
  bool keep_samples = false;       // keep the samples for the constraint evidence check
  std::function<void(const ccsp::CcspProgress&)> on_progress;
};

enum class CheckOutcome { kSuccess, kProgramError, kInfeasible, kGoalNotMet };
std::string_view ToString(CheckOutcome outcome);

struct PlanCheck {
  CheckOutcome outcome = CheckOutcome::kProgramError;
  std::optional<program::ProgramError> program_error;  // load-time error
  std::optional<ccsp::CcspResult> ccsp;
  std::optional<domains::Outcome> execution;
  std::optional<domains::GoalResult> goal;
  Plan executed_plan;      // the feasible plan, cut at the task's max_env_steps
  bool truncated = false;  // the plan was longer than max_env_steps
  std::vector<agents::FailureExample> examples;
  std::string feedback;  // empty on success
  program::ParameterDomain domain;
  double load_seconds = 0.0, ccsp_seconds = 0.0, execute_seconds = 0.0;

  agents::FailureKind failure_kind() const;
};

// The program sees instance.MakeProgramApi() (the observed state). An Error is an
// infrastructure failure (a sandbox worker that could not start), never the program's fault:
// methods return it from RunEpisode instead of feeding it back.
Result<PlanCheck> CheckProgram(std::string_view code, const domains::TaskInstance& instance,
                               program::ProgramRuntime& runtime, const PlanCheckOptions& options);

// Executes a found plan on the instance's true scene and judges the goal, filling
// check.executed_plan/truncated/execution/goal/outcome/feedback/examples (the part of
// CheckProgram after CCSP; methods that write grounded plans use it directly after their own
// simulation check). `solution_text` names where the plan came from in the feedback
// ("sample 12", "your action list").
Status ExecuteAndJudge(const Plan& plan, const domains::TaskInstance& instance,
                       const PlanCheckOptions& options, std::string_view solution_text,
                       PlanCheck& check);

Json ToJson(const PlanCheck& check);
Json ToJson(const program::ProgramError& error);

}  // namespace ifl::methods
