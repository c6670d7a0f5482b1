#include "cli/scene_source.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "domains/drawing/turtle_state.h"
#include "domains/scene_json.h"
#include "domains/scene_validation.h"
#include "domains/task_catalog.h"
#include "domains/task_registry.h"
#include "llm/provider_factory.h"
#include "methods/goal_instance.h"
#include "methods/task_file.h"

namespace ifl::cli {

void SceneSource::AddOptions(CLI::App& command) {
  command.add_option("--task", task,
                     fmt::format("task name ({})", fmt::join(domains::CatalogNames(), ", ")));
  command.add_option("--seed", seed, "episode seed of the generated scene")->capture_default_str();
  command.add_option("--scene", scene_file, "load the scene from this JSON file instead");
}

Status SceneSource::ValidateLoadedScene(const domains::TaskInstance& instance) const {
  if (const sim::Scene* scene = instance.ObservedTabletopScene()) {
    return domains::ValidateTabletopScene(*scene, scene_file);
  }
  IFL_ASSIGN_OR_RETURN(
      drawing::TurtleState state,
      drawing::TurtleStateFromJson(Json::parse(instance.SceneJson().dump()), scene_file));
  return domains::ValidateDrawingScene(state, scene_file);
}

void SceneSource::AddGoalOptions(CLI::App& command) {
  command.add_option(
      "--goal", goal,
      "your own goal in words; replaces the task's goal sentence (docs/own-tasks.md)");
  command.add_option("--predicate", predicates,
                     "a goal predicate in the constraint notation, e.g. \"On(object_3, object_7)\" "
                     "or \"forall b in blocks(red): Inside(b, object_0)\" (repeatable)");
  command.add_option("--task-file", task_file,
                     "an own task in TOML: goal, scene, budget, predicates (docs/own-tasks.md)");
  command.add_option(
      "--judge", judge,
      "judge model of a goal the predicates cannot decide, and the VLM of --goal-check: a "
      "provider spec, or none");
  command
      .add_option("--goal-check", goal_check,
                  "who decides the goal: programmatic (the task's check, the predicates or the "
                  "text judge), vlm (the judge model on renders before/after) or both (the "
                  "programmatic verdict decides, the VLM's is recorded beside it)")
      ->capture_default_str();
}

Result<std::unique_ptr<domains::TaskInstance>> SceneSource::ApplyGoal(
    std::unique_ptr<domains::TaskInstance> instance) const {
  methods::GoalOptions options;
  options.goal = goal;
  for (std::size_t i = 0; i < predicates.size(); ++i) {
    IFL_ASSIGN_OR_RETURN(
        constraints::Formula f,
        constraints::ParseFormula(predicates[i], fmt::format("--predicate[{}]", i)));
    options.predicates.push_back(std::move(f));
  }
  IFL_ASSIGN_OR_RETURN(options.goal_check, methods::ParseGoalCheck(goal_check));
  if (!methods::ChangesGoal(options)) return instance;
  options.judge_spec = judge.empty() ? default_judge : judge;
  if (options.goal_check != methods::GoalCheck::kProgrammatic) {
    if (instance->ObservedTabletopScene() == nullptr) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("--goal-check {}: the VLM looks at renders of a tabletop "
                                   "scene; task {} has none",
                                   goal_check, instance->info().name));
    }
    if (options.judge_spec == "none") {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("--goal-check {} needs a judge model (the VLM): give --judge "
                                   "SPEC, not none",
                                   goal_check));
    }
  }
  if (judge.empty() && default_judge_provider) {
    options.judge = default_judge_provider;
  } else if (options.judge_spec != "none") {
    IFL_ASSIGN_OR_RETURN(options.judge, llm::MakeProvider(options.judge_spec));
  }
  options.judge_seed = seed;
  return methods::WithGoal(std::move(instance), std::move(options));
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

namespace {

// The catalog task whose skills a bare --scene file with an own goal uses: its domain's first.
Result<std::string> BaseTaskOfScene(const std::string& scene_file) {
  IFL_ASSIGN_OR_RETURN(Json j, ReadJsonFile(scene_file));
  if (j.is_object() && j.value("domain", "") == "drawing") return std::string("star");
  if (j.is_object() && j.contains("objects") && j["objects"].is_array()) {
    for (const Json& o : j["objects"]) {
      const std::string category = o.is_object() ? o.value("category", "") : "";
      if (auto kind = sim::ObjectKindFromName(category); kind && sim::IsYcb(*kind)) {
        return std::string("ycb-packing");
      }
    }
  }
  return std::string("unstack");
}

}  // namespace

Result<std::unique_ptr<domains::TaskInstance>> SceneSource::ResolveInstance(
    const domains::InstanceOptions& options) const {
  if (!task_file.empty()) {
    if (!task.empty() || !scene_file.empty() || !goal.empty() || !predicates.empty()) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "--task-file gives the task, scene, goal and predicates: drop --task, "
                       "--scene, --goal and --predicate");
    }
    IFL_ASSIGN_OR_RETURN(methods::TaskFile file, methods::LoadTaskFile(task_file));
    const std::string spec = judge.empty() ? default_judge : judge;
    std::shared_ptr<llm::Provider> judge_provider;
    if (judge.empty() && default_judge_provider) {
      judge_provider = default_judge_provider;
    } else if (spec != "none") {
      IFL_ASSIGN_OR_RETURN(judge_provider, llm::MakeProvider(spec));
    }
    IFL_ASSIGN_OR_RETURN(auto instance, methods::MakeTaskFileInstance(
                                            file, seed, options, std::move(judge_provider), spec));
    return ApplyGoal(std::move(instance));  // --goal-check vlm|both (goal, predicates are empty)
  }
  if (task.empty() && !scene_file.empty() && (!goal.empty() || !predicates.empty())) {
    IFL_ASSIGN_OR_RETURN(std::string base, BaseTaskOfScene(scene_file));
    IFL_ASSIGN_OR_RETURN(auto instance, domains::LoadInstance(base, scene_file, options));
    IFL_TRY(ValidateLoadedScene(*instance));
    return ApplyGoal(std::move(instance));
  }
  if (task.empty()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("give --task NAME or --task-file FILE (valid tasks: {})",
                                 fmt::join(domains::CatalogNames(), ", ")));
  }
  std::unique_ptr<domains::TaskInstance> instance;
  if (!scene_file.empty()) {
    IFL_ASSIGN_OR_RETURN(instance, domains::LoadInstance(task, scene_file, options));
    IFL_TRY(ValidateLoadedScene(*instance));
  } else {
    IFL_ASSIGN_OR_RETURN(instance, domains::MakeInstance(task, seed, options));
  }
  return ApplyGoal(std::move(instance));
}

Result<sim::Scene> SceneSource::Resolve(const domains::Task* t) const {
  if (!scene_file.empty()) {
    IFL_ASSIGN_OR_RETURN(sim::Scene scene, domains::LoadSceneFile(scene_file));
    IFL_TRY(domains::ValidateTabletopScene(scene, scene_file));
    return scene;
  }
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
