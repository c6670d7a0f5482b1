// A CCSP problem on a task instance of any domain (domains/task_instance.h): the instance's
// program API with its observed state, a model-written program loaded into the sandboxed
// runtime (one PythonProgram worker per thread), the instance's simulators of the true scene
// (one per thread), and execution of a found plan with the task's goal check. This is what
// `instructflow solve`, the benchmark and the integration tests run; the plain CcspProblem
// stays domain-agnostic.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "ccsp/ccsp_solver.h"
#include "domains/program_api.h"
#include "domains/task_instance.h"
#include "program/python_program.h"

namespace ifl::ccsp {

class TaskProblem {
 public:
  // Loads `reply` against instance.MakeProgramApi(), extracted by the one rule of
  // program/code_extraction.h (fenced code as the protocol does; an unfenced .py file whole).
  // Errors: any load error of the program (syntax, a bad domain, ...), whose message is the
  // runtime's located diagnostic. This overload borrows `instance`, which must outlive the problem
  // (an episode's instance, the methods' EpisodeSpec::instance).
  static Result<std::unique_ptr<TaskProblem>> Create(const domains::TaskInstance& instance,
                                                     std::string_view reply,
                                                     program::RuntimeOptions runtime = {});
  // The same, owning the instance.
  static Result<std::unique_ptr<TaskProblem>> Create(
      std::unique_ptr<const domains::TaskInstance> instance, std::string_view reply,
      program::RuntimeOptions runtime = {});
  // The catalog task `task` for `seed` (domains::MakeInstance with `options`, e.g. the
  // embodied drawing twin), owned by the problem. Errors also: an unknown task (the message
  // lists the valid ones) and a scene or twin that cannot be built.
  static Result<std::unique_ptr<TaskProblem>> ForTask(std::string_view task, std::uint64_t seed,
                                                      std::string_view reply,
                                                      const domains::InstanceOptions& options = {},
                                                      program::RuntimeOptions runtime = {});

  // Factories for SolveCcsp: instance().MakeSimulator() per call, and a PythonProgram per
  // call (the first call hands out the program loaded by Create). A later load that fails
  // returns null, which SolveCcsp reports; load_error() then holds the reason. The problem
  // must outlive the returned CcspProblem.
  CcspProblem Problem();

  const domains::TaskInstance& instance() const { return *instance_; }
  const domains::TaskInfo& info() const { return instance_->info(); }
  // The task's paper budget (1000 samples; 10000 for drawing), the default of `solve`.
  std::int64_t DefaultBudget() const { return info().budget.paper_samples; }
  const domains::ProgramApi& api() const { return api_; }
  const program::ParameterDomain& domain() const { return domain_; }
  const std::string& code() const { return code_; }
  // The code extraction's remark (an unfenced file, a ```py fence, a corrected second
  // version), or empty.
  const std::string& note() const { return note_; }
  const std::string& load_error() const { return load_error_; }

  // The paper's "real" run of a found plan: instance().Execute (blocks: full physics with
  // seeded place noise; drawing: the lines replayed on the canvas) and the goal check.
  Result<domains::Outcome> Execute(const Plan& plan,
                                   const domains::ExecutionRequest& request) const {
    return instance_->Execute(plan, request);
  }
  // With no noise and the instance's seed as the noise stream's seed.
  Result<domains::Outcome> Execute(const Plan& plan) const {
    return Execute(plan, domains::ExecutionRequest{.seed = instance_->seed()});
  }

 private:
  TaskProblem() = default;
  static Result<std::unique_ptr<TaskProblem>> Load(
      std::shared_ptr<const domains::TaskInstance> instance, std::string_view reply,
      program::RuntimeOptions runtime);

  std::shared_ptr<const domains::TaskInstance> instance_;  // owning or not (see Create)
  domains::ProgramApi api_;
  std::unique_ptr<program::ProgramRuntime> runtime_;
  std::unique_ptr<program::PythonProgram> first_;
  program::ParameterDomain domain_;
  std::string code_;
  std::string note_;
  std::string load_error_;
};

// The total number of violations over the executed steps of `outcome`.
int ViolationCount(const domains::Outcome& outcome);

}  // namespace ifl::ccsp
