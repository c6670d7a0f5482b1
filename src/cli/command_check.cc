// `instructflow check`: steps a plan through the task's twin, printing every violation of
// every step, then executes it (blocks: full physics; drawing: the lines replayed on the
// canvas) and prints the goal check. Works on every task of the catalog.
//   instructflow check --task pyramid --seed 1 --plan plan.json [--noise 0.005]
//                      [--ycb-dir DIR]  (YCB objects from the real meshes)
//   instructflow check --task star --seed 1 --plan lines.json [--planar]
// Exit code: 0 when the plan is feasible in the twin and execution meets the goal, 1 when
// either fails, 2 on bad input.
#include <fmt/core.h>

#include "cli/commands.h"
#include "cli/scene_source.h"
#include "cli/twin_option.h"
#include "core/action.h"
#include "core/json.h"
#include "core/terminal_text.h"
#include "domains/task_instance.h"

namespace ifl::cli {

namespace {

struct CheckArgs {
  SceneSource source;
  std::string plan_file;
  double noise = 0.0;
  bool planar = false;  // drawing: the planar twin instead of the embodied one
  std::string ycb_dir;
};

CheckArgs& ParsedCheckArgs() {
  static CheckArgs args;
  return args;
}

Result<Plan> LoadPlan(const std::string& path) {
  IFL_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  IFL_ASSIGN_OR_RETURN(Json j, ParseJson(text, path));
  return PlanFromJson(j, path);
}

int RunCheck() {
  const CheckArgs& args = ParsedCheckArgs();
  auto instance =
      args.source.ResolveInstance(WithTwin({.ycb_mesh_dir = args.ycb_dir}, args.planar));
  if (!instance) return Fail(instance.error().ToString());
  const domains::TaskInstance& task = **instance;
  const domains::TaskInfo& info = task.info();
  auto plan = LoadPlan(args.plan_file);
  if (!plan) return Fail(plan.error().ToString());
  if (auto ok = task.ValidatePlan(*plan, args.plan_file); !ok) return Fail(ok.error().ToString());
  if (int(plan->size()) > info.budget.max_env_steps) {
    return Fail(fmt::format("{}: the plan has {} actions; task {} executes at most {}",
                            args.plan_file, plan->size(), info.name, info.budget.max_env_steps));
  }

  // Planning check: every step in the twin, every violation printed.
  if (const std::string twin = TwinLine(info, args.planar); !twin.empty()) {
    fmt::print("{}\n", twin);
  }
  if (const std::string geometry = GeometryLine(task); !geometry.empty()) {
    fmt::print("{}\n", geometry);
  }
  std::unique_ptr<sim::PlanSimulator> twin = task.MakeSimulator();
  int violations = 0;
  for (std::size_t i = 0; i < plan->size(); ++i) {
    const Action& a = (*plan)[i];
    for (const Violation& v : twin->Step(a, int(i))) {
      fmt::print("Step {}, Action {}, Violation: {}\n", i, a.name, v.message);
      ++violations;
    }
  }
  fmt::print("Twin: {} violation{} in {} step{}\n", violations, violations == 1 ? "" : "s",
             plan->size(), plan->size() == 1 ? "" : "s");

  // Execution: blocks run full physics with optional seeded noise on place poses; drawing
  // replays the lines on the canvas.
  auto run = task.Execute(
      *plan, domains::ExecutionRequest{.place_noise_stddev = args.noise, .seed = args.source.seed});
  if (!run) return Fail(run.error().ToString());
  for (std::size_t i = 0; i < run->step_violations.size(); ++i) {
    for (const Violation& v : run->step_violations[i]) {
      fmt::print("Execution step {}, Action {}, Violation: {}\n", i, (*plan)[i].name, v.message);
    }
  }
  const domains::GoalResult& goal = run->goal;
  fmt::print("Goal ({}): {}: {}\n", info.name,
             goal.judged_by == "none" ? "not judged"
             : goal.met               ? "met"
                                      : "not met",
             goal.reason);
  if (goal.judged_by != "check") fmt::print("Judged by: {}\n", goal.judged_by);
  // --goal-check vlm|both: the verdict that did not decide, and whether the two agree.
  if (goal.details.is_object() && goal.details.contains("verdicts")) {
    const Json& v = goal.details["verdicts"];
    for (const char* who : {"programmatic", "vlm"}) {
      if (!v.contains(who) || (*who == 'v') == (goal.judged_by == "vlm")) continue;
      fmt::print("{} verdict: {}: {}\n", *who == 'v' ? "VLM" : "Programmatic",
                 v[who].value("met", false) ? "met" : "not met",
                 EscapeControl(v[who].value("reason", std::string())));
    }
    if (v.contains("agree")) {
      fmt::print("The VLM {} the programmatic check\n",
                 v["agree"].get<bool>() ? "agrees with" : "disagrees with");
    }
  }
  if (goal.judged_by == "none") fmt::print("Final state: {}\n", run->final_state.dump());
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
            ParsedCheckArgs().source.AddOptions(*c);
            ParsedCheckArgs().source.AddGoalOptions(*c);
            c->add_option(
                 "--plan", ParsedCheckArgs().plan_file,
                 "JSON list of actions: [{\"name\": \"pick\", \"params\": [x, y, z]}, ...] or "
                 "{\"plan\": [...]}")
                ->required();
            c->add_option("--noise", ParsedCheckArgs().noise,
                          "std. dev. (m) of Gaussian noise on executed place x, y (blocks)")
                ->capture_default_str();
            AddPlanarFlag(*c, ParsedCheckArgs().planar);
            c->add_option("--ycb-dir", ParsedCheckArgs().ycb_dir,
                          "YCB dataset folder: build YCB objects from "
                          "<id>_<name>/google_16k/nontextured.ply as convex pieces");
          },
          RunCheck};
}

}  // namespace ifl::cli
