// check(scene, plan): the plan stepped through the twin with every violation of every step,
// then executed (blocks: full physics; drawing: the lines replayed) with the goal check; the
// calls of `instructflow check`. The GIL is released while the twin runs.
#include <fmt/core.h>

#include "core/action.h"
#include "domains/task_instance.h"
#include "python/bindings.h"
#include "python/errors.h"
#include "python/json_convert.h"

namespace ifl::python {

namespace {

Json ViolationJson(std::size_t step, const Action& action, const Violation& v) {
  Json j = ToJson(v);
  j["step"] = step;
  j["action"] = action.name;
  return j;
}

py::object Check(const SceneHandle& scene, py::handle plan_value, double noise,
                 std::uint64_t seed) {
  const domains::TaskInstance& task = *scene.instance;
  const domains::TaskInfo& info = task.info();
  if (noise < 0) {
    RaiseInvalid(fmt::format("noise must be >= 0, got {}", noise));
  }
  Json plan_json = Unwrap(FromPython(plan_value, "plan"));
  Plan plan = Unwrap(PlanFromJson(plan_json, "plan"));
  Unwrap(task.ValidatePlan(plan, "plan"));
  if (int(plan.size()) > info.budget.max_env_steps) {
    RaiseInvalid(fmt::format("plan: the plan has {} actions; task {} executes at most {}",
                             plan.size(), info.name, info.budget.max_env_steps));
  }

  Json twin = Json::array();
  Result<domains::Outcome> run;
  {
    py::gil_scoped_release nogil;
    std::unique_ptr<sim::PlanSimulator> simulator = task.MakeSimulator();
    for (std::size_t i = 0; i < plan.size(); ++i) {
      for (const Violation& v : simulator->Step(plan[i], int(i))) {
        twin.push_back(ViolationJson(i, plan[i], v));
      }
    }
    run = task.Execute(plan, domains::ExecutionRequest{.place_noise_stddev = noise, .seed = seed});
  }
  domains::Outcome outcome = Unwrap(std::move(run));
  Json executed = Json::array();
  for (std::size_t i = 0; i < outcome.step_violations.size() && i < plan.size(); ++i) {
    for (const Violation& v : outcome.step_violations[i]) {
      executed.push_back(ViolationJson(i, plan[i], v));
    }
  }
  Json out{{"task", info.name},
           {"seed", seed},
           {"plan", ToJson(plan)},
           {"violations", twin},
           {"execution_violations", executed},
           {"executed_actions", outcome.executed_actions},
           {"goal", {{"met", outcome.goal.met}, {"reason", outcome.goal.reason}}},
           {"final_state", outcome.final_state}};
  return ToPython(out);
}

}  // namespace

void BindCheck(py::module_& m) {
  m.def("check", &Check, py::arg("scene"), py::arg("plan"), py::arg("noise"), py::arg("seed"),
        "Steps `plan` through the twin and executes it (see instructflow.check).");
}

}  // namespace ifl::python
