// A CCSP problem on a registered task: the task's scene for a seed, one immutable twin model
// shared by every thread, and a model-written program loaded into the sandboxed runtime (one
// PythonProgram worker per thread). This is what `instructflow solve` and the integration
// tests run; the plain CcspProblem stays domain-agnostic.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "ccsp/ccsp_solver.h"
#include "domains/program_api.h"
#include "domains/task.h"
#include "program/python_program.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace ifl::ccsp {

class TaskProblem {
 public:
  // Generates the task's scene for `seed`, builds its twin model and loads `reply` (a model
  // reply with fenced code, extracted as the protocol does; text without a ``` fence is taken
  // as bare Python, e.g. a .py file). Errors: a domain without a program API, a scene
  // or twin that cannot be built, and any load error of the program (syntax, a bad domain,
  // ...), whose message is the runtime's located diagnostic.
  static Result<std::unique_ptr<TaskProblem>> Create(const domains::Task& task, std::uint64_t seed,
                                                     std::string_view reply,
                                                     program::RuntimeOptions runtime = {});

  // Factories for SolveCcsp: a Twin on the shared model per call, and a PythonProgram per
  // call (the first call hands out the program loaded by Create). A later load that fails
  // returns null, which SolveCcsp reports; load_error() then holds the reason.
  CcspProblem Problem();

  const domains::Task& task() const { return *task_; }
  const sim::Scene& scene() const { return scene_; }
  const std::shared_ptr<const sim::TwinModel>& twin_model() const { return model_; }
  const program::ParameterDomain& domain() const { return domain_; }
  const std::string& code() const { return code_; }
  const std::string& load_error() const { return load_error_; }

  // The paper's "real" run of a found plan: full-physics execution (sim::Execute) with the
  // task's goal check on the final state. `noise` is the std. dev. (m) on place x, y.
  struct Execution {
    sim::ExecutionResult run;
    domains::GoalResult goal;
    int violations = 0;
  };
  Execution Execute(const Plan& plan, double noise = 0.0) const;

 private:
  TaskProblem() = default;

  const domains::Task* task_ = nullptr;
  std::uint64_t seed_ = 0;
  sim::Scene scene_;
  std::shared_ptr<const sim::TwinModel> model_;
  domains::ProgramApi api_;
  std::unique_ptr<program::ProgramRuntime> runtime_;
  std::unique_ptr<program::PythonProgram> first_;
  program::ParameterDomain domain_;
  std::string code_;
  std::string load_error_;
};

}  // namespace ifl::ccsp
