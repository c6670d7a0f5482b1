#include "cli/scene_source.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "domains/scene_json.h"
#include "domains/task_catalog.h"
#include "domains/task_registry.h"

namespace ifl::cli {

void SceneSource::AddOptions(CLI::App& command) {
  command.add_option("--task", task,
                     fmt::format("task name ({})", fmt::join(domains::CatalogNames(), ", ")));
  command.add_option("--seed", seed, "episode seed of the generated scene")->capture_default_str();
  command.add_option("--scene", scene_file, "load the scene from this JSON file instead");
}

Result<const domains::Task*> SceneSource::ResolveTask(bool require_task) const {
  if (task.empty()) {
    if (!require_task) return nullptr;
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("--task is required (valid tasks: {})",
                                 fmt::join(domains::CatalogNames(), ", ")));
  }
  IFL_TRY(domains::LookupEntry(task));
  if (const domains::Task* t = domains::FindTask(task)) return t;
  return MakeError(ErrorCode::kInvalidArgument,
                   fmt::format("task {} is not a tabletop task (it has no sim::Scene)", task));
}

Result<std::unique_ptr<domains::TaskInstance>> SceneSource::ResolveInstance(
    const domains::InstanceOptions& options) const {
  if (task.empty()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("--task is required (valid tasks: {})",
                                 fmt::join(domains::CatalogNames(), ", ")));
  }
  if (!scene_file.empty()) return domains::LoadInstance(task, scene_file, options);
  return domains::MakeInstance(task, seed, options);
}

Result<sim::Scene> SceneSource::Resolve(const domains::Task* t) const {
  if (!scene_file.empty()) return domains::LoadSceneFile(scene_file);
  if (t == nullptr) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("give --task NAME (with --seed N) or --scene FILE (valid tasks: "
                                 "{})",
                                 fmt::join(domains::CatalogNames(), ", ")));
  }
  auto scene = t->SceneForSeed(seed);
  if (!scene) return std::unexpected(scene.error().WithContext(fmt::format("task {}", t->name)));
  return scene;
}

}  // namespace ifl::cli
