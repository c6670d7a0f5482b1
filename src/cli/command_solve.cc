// `instructflow solve`: runs CCSP for a plan program (a model reply or a .py file) on a
// task's scene (any domain of the catalog), with a progress bar on stderr, prints the feasible
// plan or the feedback and ranked modes, then executes the plan (blocks: full physics;
// drawing: the lines replayed on the canvas) and prints the goal check.
//   instructflow solve --task unstack --seed 0 --program prog.py [--threads N] [--budget B]
//                      [--top-k K] [--batch G] [--json] [--quiet] [--noise S]
//   instructflow solve --task star --seed 1 --program star.py [--planar]
//   instructflow solve --task star --scene scene.json --program star.py
//   instructflow solve --task-file examples/tasks/two-towers.toml --seed 3 --program p.py
//   instructflow solve --task pyramid --program p.py --sampler guided --constraint "dx ∈ [0, 0.01]"
// Exit code: 0 when a plan is found and execution meets the goal, 1 when CCSP finds no plan,
// the goal is not met or execution fails (printed after the CCSP result), 2 on bad input
// (unknown task, bad scene file, unreadable or invalid program).
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>

#include "ccsp/task_problem.h"
#include "cli/commands.h"
#include "cli/scene_source.h"
#include "cli/twin_option.h"
#include "core/bounded_read.h"
#include "core/json.h"
#include "core/terminal_text.h"
#include "domains/task_catalog.h"
#include "methods/solve_options.h"
#include "program/code_extraction.h"
#include "sim/ycb_shapes.h"

namespace ifl::cli {

namespace {

struct SolveArgs {
  // --task/--seed/--scene or --task-file, with --goal, --predicate, --judge. The seed also
  // seeds sampling and execution noise (default 0, set where the options are added).
  SceneSource source;
  std::string program;
  int threads = 1;
  std::int64_t budget = 0;  // 0: the paper's budget of the task
  int top_k = 2;
  // 0: adaptive, the methods' default (ccsp/batch_sizer.h); results do not depend on it
  int batch = 0;
  bool json = false;
  bool quiet = false;
  bool planar = false;  // drawing: the planar twin instead of the embodied one
  std::string ycb_dir;
  double noise = 0.0;
  std::string sampler = "rejection";
  std::vector<std::string> constraints;  // --constraint: formulas guiding guided/cem
};

SolveArgs& ParsedSolveArgs() {
  static SolveArgs args;
  return args;
}

// A one-line progress bar redrawn on stderr. It only observes counts: the result does not
// depend on it.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled), tty_(::isatty(2) != 0) {}
  void Update(const ccsp::CcspProgress& p) {
    if (!enabled_) return;
    const double s = std::chrono::duration<double>(Clock::now() - start_).count();
    const int width = 30;
    const int filled = p.budget > 0 ? int(width * p.completed / p.budget) : width;
    fmt::print(stderr, "{}[{}{}] {}/{} samples, {:.0f}/s{}{}", tty_ ? "\r" : "",
               std::string(std::size_t(filled), '#'), std::string(std::size_t(width - filled), '.'),
               p.completed, p.budget, s > 0 ? double(p.completed) / s : 0.0,
               p.feasible_found ? ", feasible found" : "", tty_ && !p.finished ? "" : "\n");
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool tty_;
  Clock::time_point start_ = Clock::now();
};

std::string ParamText(const ActionParam& v) {
  if (const double* d = std::get_if<double>(&v)) return fmt::format("{:.4f}", *d);
  if (const std::string* s = std::get_if<std::string>(&v)) return fmt::format("\"{}\"", *s);
  if (const Pose* p = std::get_if<Pose>(&v)) return p->ToString(4);
  return "?";
}

int RunSolve() {
  const SolveArgs& args = ParsedSolveArgs();
  if (args.threads < 1) return Fail(fmt::format("--threads must be >= 1, got {}", args.threads));
  if (args.noise < 0) return Fail(fmt::format("--noise must be >= 0, got {}", args.noise));
  auto instance =
      args.source.ResolveInstance(WithTwin({.ycb_mesh_dir = args.ycb_dir}, args.planar));
  if (!instance) return Fail(instance.error().ToString());
  auto text = ReadBoundedFile(args.program, program::kMaxProgramBytes, "program");
  if (!text) return Fail(text.error().ToString());
  auto problem = ccsp::TaskProblem::Create(
      std::unique_ptr<const domains::TaskInstance>(std::move(*instance)), *text);
  if (!problem) {
    std::string msg = problem.error().ToString();
    for (char& c : msg) {
      if (c == '\n') c = ' ';
    }
    return Fail(fmt::format("{}: {}", args.program, msg));
  }
  ccsp::TaskProblem& p = **problem;
  const domains::TaskInfo& info = p.info();
  // A .py file is meant to be taken whole; any other remark of the extraction is printed.
  const bool whole_py_file = std::filesystem::path(args.program).extension() == ".py" &&
                             p.note().starts_with("no fenced code block;");
  if (!p.note().empty() && !whole_py_file) {
    fmt::print(stderr, "instructflow: note: {}: {}\n", args.program, p.note());
  }

  auto solve_options = methods::MakeSolveOptions(p, {.budget = args.budget,
                                                     .threads = args.threads,
                                                     .seed = args.source.seed,
                                                     .top_k = args.top_k,
                                                     .batch = args.batch,
                                                     .sampler = args.sampler,
                                                     .constraints = args.constraints,
                                                     .sampler_option = "--sampler",
                                                     .constraint_option = "--constraint"});
  if (!solve_options) return Fail(solve_options.error().ToString());
  ccsp::CcspOptions& options = *solve_options;
  ProgressBar bar(!args.quiet);
  std::mutex mu;
  options.on_progress = [&](const ccsp::CcspProgress& progress) {
    std::lock_guard lock(mu);
    bar.Update(progress);
  };
  auto result = ccsp::SolveCcsp(p.Problem(), options);
  if (!result) {
    const std::string extra = p.load_error().empty() ? "" : " (" + p.load_error() + ")";
    return Fail(result.error().ToString() + extra);
  }
  const ccsp::CcspResult& r = *result;
  ccsp::FeedbackOptions feedback;
  feedback.top_k = args.top_k;

  // An execution error (an infrastructure failure) is reported after the CCSP result, which is
  // never lost.
  std::optional<domains::Outcome> exec;
  std::string exec_error;
  if (r.feasible) {
    auto run = p.Execute(r.plan, domains::ExecutionRequest{.place_noise_stddev = args.noise,
                                                           .seed = args.source.seed});
    if (run) {
      exec = std::move(*run);
    } else {
      exec_error = run.error().ToString();
    }
  }

  if (args.json) {
    Json j;
    j["task"] = info.name;
    j["domain"] = info.domain;
    if (info.domain == "drawing") j["twin"] = args.planar ? "planar" : "embodied";
    j["seed"] = args.source.seed;
    if (const sim::Scene* scene = p.instance().ObservedTabletopScene();
        scene && info.domain == "ycb") {
      j["ycb_geometry"] = sim::YcbGeometryRecord(*scene);
    }
    j["ccsp"] = ccsp::ToJson(r);
    if (!p.note().empty() && !whole_py_file) j["note"] = p.note();
    j["feedback"] = r.Feedback(feedback);
    if (exec) {
      j["execution"] = {{"violations", ccsp::ViolationCount(*exec)},
                        {"executed_actions", exec->executed_actions},
                        {"goal_met", exec->goal.met},
                        {"goal_reason", exec->goal.reason}};
    } else if (!exec_error.empty()) {
      j["execution"] = {{"error", exec_error}};
    }
    fmt::print("{}\n", j.dump(2));
  } else {
    const ccsp::CcspTiming& t = r.timing;
    fmt::print("Task {} seed {}: {} parameter{}, budget {}, {} thread{}\n", info.name,
               args.source.seed, r.parameters.size(), r.parameters.size() == 1 ? "" : "s", r.budget,
               t.threads, t.threads == 1 ? "" : "s");
    if (const std::string twin = TwinLine(info, args.planar); !twin.empty()) {
      fmt::print("{}\n", twin);
    }
    if (const std::string geometry = GeometryLine(p.instance()); !geometry.empty()) {
      fmt::print("{}\n", geometry);
    }
    if (!r.guidance.is_null()) {
      for (const Json& n : r.guidance["narrowed"]) {
        fmt::print("Guided: {} narrowed from [{}, {}] to [{}, {}] by {}\n",
                   n["parameter"].get<std::string>(), n["from"][0].get<double>(),
                   n["from"][1].get<double>(), n["to"][0].get<double>(), n["to"][1].get<double>(),
                   n["constraint"].get<std::string>());
      }
      for (const Json& n : r.guidance["ignored"]) {
        fmt::print("Guided: ignored {}\n", n.get<std::string>());
      }
      fmt::print("Guided: {} pre-physics check{}, {} redraw{}{}\n", r.guidance["checks"].size(),
                 r.guidance["checks"].size() == 1 ? "" : "s", r.redraws, r.redraws == 1 ? "" : "s",
                 r.generations > 0 ? fmt::format(", {} CEM generations", r.generations) : "");
    }
    if (r.feasible) {
      fmt::print("CCSP: feasible plan at sample {} ({} samples used)\n", *r.solution_index,
                 r.samples_used);
      for (std::size_t i = 0; i < r.parameters.size() && i < r.values.size(); ++i) {
        fmt::print("  {} = {}\n", r.parameters[i].name, ParamText(r.values[i]));
      }
      fmt::print("Plan:\n");
      for (std::size_t i = 0; i < r.plan.size(); ++i) {
        fmt::print("  {}. {}\n", i, EscapeControl(r.plan[i].ToString()));
      }
    } else {
      fmt::print("CCSP: no feasible plan in {} samples\nFeedback:\n{}\n", r.samples_used,
                 EscapeControl(r.Feedback(feedback)));
      fmt::print("Modes:\n");
      for (std::size_t i = 0; i < r.modes.size(); ++i) {
        fmt::print("  {:>3}. {} x {}\n", i + 1, r.modes[i].count, EscapeControl(r.modes[i].Text()));
      }
    }
    fmt::print(
        "Time: {:.3f} s wall, grounding {:.3f} s, simulation {:.3f} s (summed over threads)\n",
        t.total_seconds, t.ground_seconds, t.simulate_seconds);
    if (exec) {
      for (std::size_t i = 0; i < exec->step_violations.size(); ++i) {
        for (const Violation& v : exec->step_violations[i]) {
          fmt::print("Execution step {}, Action {}, Violation: {}\n", i,
                     EscapeControl(r.plan[i].name), v.message);
        }
      }
      fmt::print("Goal ({}): {}: {}\n", info.name, exec->goal.met ? "met" : "not met",
                 exec->goal.reason);
    } else if (!exec_error.empty()) {
      fmt::print("Execution failed: {}\n", exec_error);
    }
  }
  if (!exec_error.empty()) fmt::print(stderr, "instructflow: execution failed: {}\n", exec_error);
  return exec && exec->goal.met ? 0 : 1;
}

}  // namespace

Command SolveCommand() {
  return {"solve",
          [](CLI::App& app) {
            CLI::App* c = app.add_subcommand(
                "solve", "run CCSP for a plan program on a task scene, execute the plan found");
            ParsedSolveArgs().source.seed = 0;
            ParsedSolveArgs().source.AddOptions(*c);
            ParsedSolveArgs().source.AddGoalOptions(*c);
            c->add_option("--program", ParsedSolveArgs().program,
                          "a model reply with a ```python block, or a .py file")
                ->required();
            c->add_option("--threads", ParsedSolveArgs().threads, "worker threads")
                ->capture_default_str();
            c->add_option(
                "--budget", ParsedSolveArgs().budget,
                "sample budget (default: the paper's budget of the task, 1000; drawing 10000)");
            c->add_option("--top-k", ParsedSolveArgs().top_k, "modes in the feedback text")
                ->capture_default_str();
            c->add_option(
                 "--batch", ParsedSolveArgs().batch,
                 "samples grounded per worker round trip (0: adaptive, from the measured costs)")
                ->capture_default_str();
            c->add_flag("--json", ParsedSolveArgs().json, "print the result as JSON");
            c->add_flag("--quiet", ParsedSolveArgs().quiet, "no progress bar");
            AddPlanarFlag(*c, ParsedSolveArgs().planar);
            c->add_option("--ycb-dir", ParsedSolveArgs().ycb_dir,
                          "YCB dataset folder: build YCB objects from "
                          "<id>_<name>/google_16k/nontextured.ply as convex pieces");
            c->add_option("--sampler", ParsedSolveArgs().sampler,
                          "rejection (PRoC3S), guided (narrowed domain, pre-physics checks) or cem")
                ->capture_default_str();
            c->add_option(
                "--constraint", ParsedSolveArgs().constraints,
                "a constraint guiding --sampler guided/cem (repeatable; docs/constraints.md)");
            c->add_option("--noise", ParsedSolveArgs().noise,
                          "std. dev. (m) of Gaussian noise on executed place x, y (blocks)")
                ->capture_default_str();
          },
          RunSolve};
}

}  // namespace ifl::cli
