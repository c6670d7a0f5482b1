// `instructflow check`: steps a plan through the task's twin, printing every violation of
// every step, then executes it with full physics and prints the goal check.
//   instructflow check --task pyramid --seed 1 --plan plan.json [--noise 0.005]
// Exit code: 0 when the plan is feasible in the twin and execution meets the goal, 1 when
// either fails, 2 on bad input.
#include <fmt/core.h>

#include "cli/commands.h"
#include "cli/scene_source.h"
#include "core/action.h"
#include "core/json.h"
#include "core/rng.h"
#include "sim/twin.h"

namespace ifl::cli {

namespace {

struct CheckArgs {
  SceneSource source;
  std::string plan_file;
  double noise = 0.0;
};

CheckArgs& Args() {
  static CheckArgs args;
  return args;
}

Result<Plan> LoadPlan(const std::string& path) {
  IFL_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  IFL_ASSIGN_OR_RETURN(Json j, ParseJson(text, path));
  return PlanFromJson(j, path);
}

int Run() {
  const CheckArgs& args = Args();
  auto task = args.source.ResolveTask(/*require_task=*/true);
  if (!task) return Fail(task.error().ToString());
  const domains::Task& t = **task;
  auto scene = args.source.Resolve(&t);
  if (!scene) return Fail(scene.error().ToString());
  auto plan = LoadPlan(args.plan_file);
  if (!plan) return Fail(plan.error().ToString());
  if (t.validate_plan) {
    if (auto ok = t.validate_plan(*plan, args.plan_file); !ok) return Fail(ok.error().ToString());
  }
  if (int(plan->size()) > t.budget.max_env_steps) {
    return Fail(fmt::format("{}: the plan has {} actions; task {} executes at most {}",
                            args.plan_file, plan->size(), t.name, t.budget.max_env_steps));
  }
  auto model = sim::TwinModel::Build(*scene, t.twin_options);
  if (!model) return Fail(model.error().ToString());

  // Planning check: every step in the twin, every violation printed.
  sim::Twin twin(*model);
  twin.Reset();
  int violations = 0;
  for (std::size_t i = 0; i < plan->size(); ++i) {
    const Action& a = (*plan)[i];
    for (const Violation& v : twin.Step(a, int(i))) {
      fmt::print("Step {}, Action {}, Violation: {}\n", i, a.name, v.message);
      ++violations;
    }
  }
  fmt::print("Twin: {} violation{} in {} step{}\n", violations, violations == 1 ? "" : "s",
             plan->size(), plan->size() == 1 ? "" : "s");

  // Execution: full physics, optional seeded noise on place poses.
  Rng rng = Rng::Derive({args.source.seed, 0x65786563 /* "exec" */});
  const sim::ExecutionResult run =
      sim::Execute(**model, *plan, sim::ExecutionOptions{.place_noise_stddev = args.noise}, rng);
  int exec_violations = 0;
  for (std::size_t i = 0; i < run.step_violations.size(); ++i) {
    for (const Violation& v : run.step_violations[i]) {
      fmt::print("Execution step {}, Action {}, Violation: {}\n", i, (*plan)[i].name, v.message);
      ++exec_violations;
    }
  }
  const domains::GoalResult goal = t.check(*scene, run.final_state);
  fmt::print("Goal ({}): {}: {}\n", t.name, goal.met ? "met" : "not met", goal.reason);
  if (violations > 0) {
    fmt::print("Verdict: infeasible: {} twin violation{}\n", violations,
               violations == 1 ? "" : "s");
  } else {
    fmt::print("Verdict: {}\n", goal.met ? "feasible, goal met" : "feasible, goal not met");
  }
  return goal.met && violations == 0 ? 0 : 1;
}

}  // namespace

Command CheckCommand() {
  return {"check",
          [](CLI::App& app) {
            CLI::App* c = app.add_subcommand(
                "check", "step a plan through the twin, execute it and check the goal");
            Args().source.AddOptions(*c);
            c->add_option(
                 "--plan", Args().plan_file,
                 "JSON list of actions: [{\"name\": \"pick\", \"params\": [x, y, z]}, ...]")
                ->required();
            c->add_option("--noise", Args().noise,
                          "std. dev. (m) of Gaussian noise on executed place x, y")
                ->capture_default_str();
          },
          Run};
}

}  // namespace ifl::cli
