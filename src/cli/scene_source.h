// Shared option handling of the commands that work on a task's scene: `--task NAME
// --seed N` generates it, `--scene FILE` loads it from JSON instead. Task names are those of
// the domain-neutral catalog (blocks and drawing).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "domains/task.h"
#include "domains/task_instance.h"
#include "llm/provider.h"
#include "sim/scene.h"

namespace ifl::cli {

struct SceneSource {
  std::string task;
  std::uint64_t seed = 1;
  std::string scene_file;
  // Own goals (docs/own-tasks.md): --goal TEXT, --predicate FORMULA (repeatable), --judge
  // SPEC|none. `default_judge` is the judge when --judge is not given (run: the planning
  // model's spec; check: none).
  std::string goal;
  std::vector<std::string> predicates;
  std::string judge;
  std::string default_judge = "none";
  // When set, the judge when --judge is not given, instead of a provider made from
  // `default_judge` (run --resume: the provider that replays the kept transcript).
  std::shared_ptr<llm::Provider> default_judge_provider;
  std::string task_file;  // --task-file FILE: an own task in TOML (methods/task_file.h)
  // --goal-check programmatic|vlm|both (methods::GoalCheck); the VLM is the judge model.
  std::string goal_check = "programmatic";

  // Adds --task, --seed and --scene to `command`.
  void AddOptions(CLI::App& command);
  // Adds --goal, --predicate, --judge, --task-file and --goal-check.
  void AddGoalOptions(CLI::App& command);
  // The named task (an unknown name is an error listing the valid ones); nullptr when
  // `require_task` is false and no --task was given.
  Result<const domains::Task*> ResolveTask(bool require_task) const;
  // The scene from --scene if given, else the task's scene for --seed (tabletop tasks only).
  Result<sim::Scene> Resolve(const domains::Task* task) const;
  // The instance of --task (any domain, domains/task_catalog.h) on the --scene file if given,
  // else for --seed. --task is required. With --goal or --predicate the instance carries the
  // own goal and its judging (methods/goal_instance.h).
  Result<std::unique_ptr<domains::TaskInstance>> ResolveInstance(
      const domains::InstanceOptions& options = {}) const;
  // `instance` with the own goal of --goal/--predicate/--judge (unchanged without them).
  Result<std::unique_ptr<domains::TaskInstance>> ApplyGoal(
      std::unique_ptr<domains::TaskInstance> instance) const;
  // Whether --goal, --predicate or --task-file gives an own goal (one a judge may decide).
  bool HasOwnGoal() const {
    return !goal.empty() || !predicates.empty() || !task_file.empty() ||
           goal_check != "programmatic";
  }
  // Scene validation (domains/scene_validation.h) of a --scene file given with an own goal.
  Status ValidateLoadedScene(const domains::TaskInstance& instance) const;
};

}  // namespace ifl::cli
