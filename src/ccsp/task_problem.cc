#include "ccsp/task_problem.h"

#include <fmt/core.h>

#include "domains/blocks/program_api.h"

namespace ifl::ccsp {

Result<std::unique_ptr<TaskProblem>> TaskProblem::Create(const domains::Task& task,
                                                         std::uint64_t seed, std::string_view reply,
                                                         program::RuntimeOptions runtime) {
  if (task.domain != "blocks") {
    return MakeError(
        ErrorCode::kInvalidArgument,
        fmt::format("task {}: domain {} has no program API for CCSP yet", task.name, task.domain));
  }
  std::unique_ptr<TaskProblem> p(new TaskProblem());
  p->task_ = &task;
  p->seed_ = seed;
  IFL_ASSIGN_OR_RETURN(p->scene_, task.SceneForSeed(seed));
  IFL_ASSIGN_OR_RETURN(p->model_, sim::TwinModel::Build(p->scene_, task.twin_options));
  p->api_ = blocks::MakeProgramApi(p->scene_);
  p->runtime_ = std::make_unique<program::ProgramRuntime>(std::move(runtime));
  // A model reply has fenced code; a .py file is bare Python.
  auto loaded = reply.find("```") != std::string_view::npos
                    ? p->runtime_->Load(reply, p->api_)
                    : p->runtime_->LoadCode(std::string(reply), p->api_);
  if (!loaded) return std::unexpected(loaded.error().ToError());
  p->first_ = std::move(*loaded);
  p->domain_ = p->first_->domain();
  p->code_ = p->first_->code();
  return p;
}

CcspProblem TaskProblem::Problem() {
  CcspProblem problem;
  problem.make_simulator = [this]() -> std::unique_ptr<sim::PlanSimulator> {
    return std::make_unique<sim::Twin>(model_);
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

TaskProblem::Execution TaskProblem::Execute(const Plan& plan, double noise) const {
  Execution e;
  Rng rng = Rng::Derive({seed_, 0x65786563 /* "exec" */});
  e.run = sim::Execute(*model_, plan, sim::ExecutionOptions{.place_noise_stddev = noise}, rng);
  for (const auto& step : e.run.step_violations) e.violations += int(step.size());
  e.goal = task_->check(scene_, e.run.final_state);
  return e;
}

}  // namespace ifl::ccsp
