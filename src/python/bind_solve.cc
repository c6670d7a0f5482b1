// solve(scene, program): CCSP for a plan program on a scene, the model-written code loaded
// into the sandboxed runtime (instructflow-worker processes, never this interpreter), then the
// plan found executed with the goal check; the calls of `instructflow solve`. The GIL is
// released while CCSP samples and the twin runs, and taken only to call `progress`.
#include <fmt/core.h>

#include <mutex>
#include <optional>

#include "ccsp/task_problem.h"
#include "methods/solve_options.h"
#include "python/bindings.h"
#include "python/errors.h"
#include "python/json_convert.h"
#include "python/runtime_options.h"

namespace ifl::python {

namespace {

struct SolveArgs {
  std::uint64_t seed = 0;
  std::int64_t budget = 0;  // 0: the task's paper budget
  int threads = 1;
  int top_k = 2;
  int batch = 0;  // 0: adaptive
  double noise = 0.0;
  bool execute = true;
  std::string sampler = "rejection";
  std::vector<std::string> constraints;  // formulas guiding the guided/cem sampler
};

py::object Solve(const SceneHandle& scene, const std::string& program, const SolveArgs& args,
                 py::object progress) {
  if (args.threads < 1) {
    RaiseInvalid(fmt::format("threads must be >= 1, got {}", args.threads));
  }
  if (args.budget < 0) {
    RaiseInvalid(fmt::format("budget must be >= 0, got {}", args.budget));
  }
  if (args.top_k < 1 || args.batch < 0 || args.noise < 0) {
    RaiseInvalid("top_k must be >= 1, batch >= 0 (0: adaptive) and noise >= 0");
  }
  std::optional<py::error_already_set> progress_error;
  std::mutex progress_mutex;
  Result<std::unique_ptr<ccsp::TaskProblem>> problem;
  Result<ccsp::CcspOptions> options;
  Result<ccsp::CcspResult> result;
  std::string load_error;
  {
    py::gil_scoped_release nogil;
    problem = ccsp::TaskProblem::Create(*scene.instance, program, PythonRuntimeOptions());
    if (problem) {
      ccsp::TaskProblem& p = **problem;
      options = methods::MakeSolveOptions(p, {.budget = args.budget,
                                              .threads = args.threads,
                                              .seed = args.seed,
                                              .top_k = args.top_k,
                                              .batch = args.batch,
                                              .sampler = args.sampler,
                                              .constraints = args.constraints,
                                              .sampler_option = "sampler",
                                              .constraint_option = "constraints"});
    }
    if (problem && options) {
      ccsp::TaskProblem& p = **problem;
      if (!progress.is_none()) {
        options->on_progress = [&](const ccsp::CcspProgress& pr) {
          std::lock_guard lock(progress_mutex);
          if (progress_error) return;
          py::gil_scoped_acquire gil;
          try {
            py::dict d;
            d["completed"] = pr.completed;
            d["budget"] = pr.budget;
            d["feasible_found"] = pr.feasible_found;
            d["finished"] = pr.finished;
            progress(d);
          } catch (py::error_already_set& e) {
            progress_error.emplace(std::move(e));
          }
        };
      }
      result = ccsp::SolveCcsp(p.Problem(), *options);
      load_error = p.load_error();
    }
  }
  if (progress_error) throw std::move(*progress_error);
  if (!problem) {
    Error e = problem.error();
    for (char& c : e.message) {
      if (c == '\n') c = ' ';
    }
    Raise(e);  // located as program[...]:LINE
  }
  if (!options) {
    {
      py::gil_scoped_release nogil;
      problem->reset();  // stops the sandbox workers without holding the GIL
    }
    RaiseInvalid(options.error().ToString());
  }
  if (!result) {
    Error e = result.error();
    if (!load_error.empty()) e.message += " (" + load_error + ")";
    Raise(e);
  }
  const ccsp::CcspResult& r = *result;
  ccsp::FeedbackOptions feedback;
  feedback.top_k = args.top_k;
  const domains::TaskInfo& info = scene.instance->info();
  Json out{{"task", info.name},
           {"domain", info.domain},
           {"seed", args.seed},
           {"ccsp", ccsp::ToJson(r)},
           {"feedback", r.Feedback(feedback)},
           {"execution", nullptr},
           {"execution_error", nullptr}};
  if (r.feasible && args.execute) {
    Result<domains::Outcome> run;
    {
      py::gil_scoped_release nogil;
      run = (*problem)->Execute(
          r.plan, domains::ExecutionRequest{.place_noise_stddev = args.noise, .seed = args.seed});
    }
    if (run) {
      Json violations = Json::array();
      for (std::size_t i = 0; i < run->step_violations.size() && i < r.plan.size(); ++i) {
        for (const Violation& v : run->step_violations[i]) {
          Json vj = ToJson(v);
          vj["step"] = i;
          vj["action"] = r.plan[i].name;
          violations.push_back(std::move(vj));
        }
      }
      out["execution"] = {{"violations", violations},
                          {"executed_actions", run->executed_actions},
                          {"goal", {{"met", run->goal.met}, {"reason", run->goal.reason}}},
                          {"final_state", run->final_state}};
    } else {
      out["execution_error"] = run.error().ToString();
    }
  }
  {
    // The problem owns sandbox workers: stop them without holding the GIL.
    py::gil_scoped_release nogil;
    problem->reset();
  }
  return ToPython(out);
}

}  // namespace

void BindSolve(py::module_& m) {
  m.def(
      "solve",
      [](const SceneHandle& scene, const std::string& program, std::uint64_t seed,
         std::int64_t budget, int threads, int top_k, int batch, double noise, bool execute,
         py::object progress, const std::string& sampler,
         const std::vector<std::string>& constraints) {
        return Solve(scene, program,
                     SolveArgs{.seed = seed,
                               .budget = budget,
                               .threads = threads,
                               .top_k = top_k,
                               .batch = batch,
                               .noise = noise,
                               .execute = execute,
                               .sampler = sampler,
                               .constraints = constraints},
                     std::move(progress));
      },
      py::arg("scene"), py::arg("program"), py::arg("seed"), py::arg("budget"), py::arg("threads"),
      py::arg("top_k"), py::arg("batch"), py::arg("noise"), py::arg("execute"), py::arg("progress"),
      py::arg("sampler"), py::arg("constraints"),
      "Runs CCSP for a plan program (see instructflow.solve).");
}

}  // namespace ifl::python
