// The domain-agnostic description of a benchmark task: its name, goal text, sample budget,
// twin options, a seeded scene generator and a programmatic goal check.
// Tasks are plain values built by each domain (blocks/blocks_tasks.h) and looked up by name
// through the registry (task_registry.h).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/action.h"
#include "core/error.h"
#include "core/json.h"
#include "core/rng.h"
#include "domains/program_api.h"
#include "sim/scene.h"
#include "sim/simulator.h"
#include "sim/twin.h"

namespace ifl::domains {

// CCSP sample budget and executed-action cap (protocol §5.2; the paper raises the budget).
struct Budget {
  int protocol_samples = 250;  // max_csp_samples of the PRoC3S configs
  int paper_samples = 1000;    // the InstructFlow paper's budget for the same task
  int max_env_steps = 20;      // executed actions beyond this are not run
};

// The outcome of a goal check: pass/fail and one line naming objects and measured values.
// `judged_by` says what decided: "check" (the catalog task's programmatic check),
// "predicates" (the goal predicates, evaluated exactly), "judge" (a judge model), "none" (no
// verdict: `--judge none`, or a free goal nothing could judge). `judge_error` is set when the
// judge model gave no usable verdict (never a success). `details` keeps the deciding output
// (per-atom verdicts, the judge's exchanges and verdict), null for the catalog check.
struct GoalResult {
  bool met = false;
  std::string reason;
  std::string judged_by = "check";
  bool judge_error = false;
  Json details = nullptr;
};

struct Task {
  std::string name;    // "unstack"; the registry key and the CLI's --task value
  std::string domain;  // "blocks"
  std::string suite;   // "paper" (the paper's tasks) or "hard" (the harder suite)
  std::string goal;    // the natural-language goal given to the planner
  Budget budget;
  sim::TwinOptions twin_options;  // e.g. stability_check on for Pyramid
  // Draws a scene; every random number comes from `rng`. Fails (never loops forever) when
  // the rejection sampler cannot place an object within its attempt cap.
  std::function<Result<sim::Scene>(Rng& rng)> generate;
  // Judges the state after execution against the task's goal; `scene` is the initial scene.
  std::function<GoalResult(const sim::Scene& scene, const sim::WorldState& state)> check;
  // Checks that every action names one of the domain's skills with the right arity and
  // parameter types; `where` prefixes the located error ("plan.json[2]").
  std::function<Status(const Plan& plan, std::string_view where)> validate_plan;
  // The Python program API of the domain (prelude + domain file) for a scene, the observed
  // one when the instance has observation noise (blocks::MakeProgramApi, ycb::MakeProgramApi).
  // Set by each domain's task list; never empty for a registered task.
  std::function<ProgramApi(const sim::Scene& scene)> program_api = {};
  // A fresh simulator over the task's twin model (CCSP makes one per thread). Empty: a plain
  // sim::Twin (blocks); YCB adds its grasp source (ycb::YcbSimulator).
  std::function<std::unique_ptr<sim::PlanSimulator>(std::shared_ptr<const sim::TwinModel>)>
      make_simulator = {};
  // YCB tasks: the same draw with the objects' geometry (resting heights, footprints) from the
  // meshes under `ycb_mesh_dir` (sim/ycb_shapes.h); empty dir = `generate`. Unset elsewhere.
  std::function<Result<sim::Scene>(Rng& rng, const std::string& ycb_mesh_dir)>
      generate_with_geometry = {};

  // The scene for an episode seed: generate(Rng(seed)), with the YCB objects' geometry from
  // `ycb_mesh_dir` where the task has YCB objects.
  Result<sim::Scene> SceneForSeed(std::uint64_t seed, const std::string& ycb_mesh_dir = {}) const {
    Rng rng(seed);
    if (generate_with_geometry && !ycb_mesh_dir.empty())
      return generate_with_geometry(rng, ycb_mesh_dir);
    return generate(rng);
  }
};

}  // namespace ifl::domains
