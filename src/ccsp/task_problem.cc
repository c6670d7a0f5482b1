#include "ccsp/task_problem.h"

#include <fmt/core.h>

#include "core/check.h"
#include "domains/task_catalog.h"

namespace ifl::ccsp {

Result<std::unique_ptr<TaskProblem>> TaskProblem::Create(const domains::TaskInstance& instance,
                                                         std::string_view reply,
                                                         program::RuntimeOptions runtime) {
  // A non-owning shared_ptr: the caller keeps the instance alive.
  return Load(std::shared_ptr<const domains::TaskInstance>(
                  std::shared_ptr<const domains::TaskInstance>(), &instance),
              reply, std::move(runtime));
}

Result<std::unique_ptr<TaskProblem>> TaskProblem::Create(
    std::unique_ptr<const domains::TaskInstance> instance, std::string_view reply,
    program::RuntimeOptions runtime) {
  IFL_CHECK(instance != nullptr, "TaskProblem::Create: null instance");
  return Load(std::shared_ptr<const domains::TaskInstance>(std::move(instance)), reply,
              std::move(runtime));
}

Result<std::unique_ptr<TaskProblem>> TaskProblem::ForTask(std::string_view task, std::uint64_t seed,
                                                          std::string_view reply,
                                                          const domains::InstanceOptions& options,
                                                          program::RuntimeOptions runtime) {
  IFL_ASSIGN_OR_RETURN(std::unique_ptr<domains::TaskInstance> instance,
                       domains::MakeInstance(task, seed, options));
  return Create(std::unique_ptr<const domains::TaskInstance>(std::move(instance)), reply,
                std::move(runtime));
}

Result<std::unique_ptr<TaskProblem>> TaskProblem::Load(
    std::shared_ptr<const domains::TaskInstance> instance, std::string_view reply,
    program::RuntimeOptions runtime) {
  std::unique_ptr<TaskProblem> p(new TaskProblem());
  p->instance_ = std::move(instance);
  p->api_ = p->instance_->MakeProgramApi();
  p->runtime_ = std::make_unique<program::ProgramRuntime>(std::move(runtime));
  // One extraction rule for model replies and .py files (program/code_extraction.h).
  auto loaded = p->runtime_->Load(reply, p->api_);
  if (!loaded) return std::unexpected(loaded.error().ToError());
  p->first_ = std::move(*loaded);
  p->domain_ = p->first_->domain();
  p->code_ = p->first_->code();
  p->note_ = p->first_->note();
  return p;
}

CcspProblem TaskProblem::Problem() {
  CcspProblem problem;
  problem.make_simulator = [this]() -> std::unique_ptr<sim::PlanSimulator> {
    return instance_->MakeSimulator();
  };
  problem.make_grounder = [this]() -> std::unique_ptr<program::Grounder> {
    if (first_) return std::move(first_);
    auto loaded = runtime_->LoadCode(code_, api_);
    if (!loaded) {
      load_error_ = loaded.error().ToError().ToString();
      return nullptr;
    }
    return std::move(*loaded);
  };
  return problem;
}

int ViolationCount(const domains::Outcome& outcome) {
  int n = 0;
  for (const auto& step : outcome.step_violations) n += int(step.size());
  return n;
}

}  // namespace ifl::ccsp
