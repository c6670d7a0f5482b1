// Shared option handling of the commands that work on a task's scene: `--task NAME
// --seed N` generates it, `--scene FILE` loads it from JSON instead. Task names are those of
// the domain-neutral catalog (blocks and drawing).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>

#include "core/error.h"
#include "domains/task.h"
#include "domains/task_instance.h"
#include "sim/scene.h"

namespace ifl::cli {

struct SceneSource {
  std::string task;
  std::uint64_t seed = 1;
  std::string scene_file;

  // Adds --task, --seed and --scene to `command`.
  void AddOptions(CLI::App& command);
  // The named task (an unknown name is an error listing the valid ones); nullptr when
  // `require_task` is false and no --task was given.
  Result<const domains::Task*> ResolveTask(bool require_task) const;
  // The scene from --scene if given, else the task's scene for --seed (tabletop tasks only).
  Result<sim::Scene> Resolve(const domains::Task* task) const;
  // The instance of --task (any domain, domains/task_catalog.h) on the --scene file if given,
  // else for --seed. --task is required.
  Result<std::unique_ptr<domains::TaskInstance>> ResolveInstance(
      const domains::InstanceOptions& options = {}) const;
};

}  // namespace ifl::cli
