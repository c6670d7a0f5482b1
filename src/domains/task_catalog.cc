#include "domains/task_catalog.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "domains/blocks/blocks_instance.h"
#include "domains/drawing/drawing_instance.h"
#include "domains/drawing/drawing_task.h"
#include "domains/drawing/turtle_state.h"
#include "domains/scene_json.h"
#include "domains/task_registry.h"
#include "domains/traps/far_canvas.h"

namespace ifl::domains {

namespace {

CatalogEntry TabletopEntry(const Task& task) {
  CatalogEntry e;
  e.info = blocks::TabletopInfo(task);
  e.tabletop = &task;
  e.instantiate = [&task](std::uint64_t seed,
                          const InstanceOptions& options) -> Result<std::unique_ptr<TaskInstance>> {
    auto scene = task.SceneForSeed(seed, options.ycb_mesh_dir);
    if (!scene)
      return std::unexpected(scene.error().WithContext(fmt::format("task {}", task.name)));
    return blocks::MakeTabletopInstance(task, std::move(*scene), seed, options);
  };
  e.load = [&task](const Json& j, std::string_view where,
                   const InstanceOptions& options) -> Result<std::unique_ptr<TaskInstance>> {
    IFL_ASSIGN_OR_RETURN(sim::Scene scene, SceneFromJson(j, where));
    return blocks::MakeTabletopInstance(task, std::move(scene), 0, options);
  };
  return e;
}

CatalogEntry DrawingEntry(drawing::DrawingGoal goal) {
  CatalogEntry e;
  e.info = drawing::DrawingInfo(goal);
  e.instantiate = [goal](std::uint64_t seed,
                         const InstanceOptions& options) -> Result<std::unique_ptr<TaskInstance>> {
    auto scene = drawing::DrawingSceneForSeed(seed);
    if (!scene) {
      return std::unexpected(
          scene.error().WithContext(fmt::format("task {}", drawing::Info(goal).name)));
    }
    return drawing::MakeDrawingInstance(goal, std::move(*scene), seed, options);
  };
  e.load = [goal](const Json& j, std::string_view where,
                  const InstanceOptions& options) -> Result<std::unique_ptr<TaskInstance>> {
    IFL_ASSIGN_OR_RETURN(drawing::TurtleState scene, drawing::TurtleStateFromJson(j, where));
    return drawing::MakeDrawingInstance(goal, std::move(scene), 0, options);
  };
  return e;
}

// far-canvas (traps suite): a drawing task with its own scene generator, check and canvas
// placement.
CatalogEntry FarCanvasEntry() {
  CatalogEntry e;
  e.info = traps::FarCanvasSpec().info;
  e.instantiate = [](std::uint64_t seed,
                     const InstanceOptions& options) -> Result<std::unique_ptr<TaskInstance>> {
    Rng rng(seed);
    auto scene = traps::GenerateFarCanvasScene(rng);
    if (!scene) return std::unexpected(scene.error().WithContext("task far-canvas"));
    return drawing::MakeDrawingInstance(traps::FarCanvasSpec(), std::move(*scene), seed, options);
  };
  e.load = [](const Json& j, std::string_view where,
              const InstanceOptions& options) -> Result<std::unique_ptr<TaskInstance>> {
    IFL_ASSIGN_OR_RETURN(drawing::TurtleState scene, drawing::TurtleStateFromJson(j, where));
    return drawing::MakeDrawingInstance(traps::FarCanvasSpec(), std::move(scene), 0, options);
  };
  return e;
}

std::vector<CatalogEntry> BuildCatalog() {
  std::vector<CatalogEntry> all;
  for (const drawing::DrawingTaskInfo& info : drawing::kDrawingTasks) {
    all.push_back(DrawingEntry(info.goal));
  }
  for (const Task& t : AllTasks()) all.push_back(TabletopEntry(t));
  all.push_back(FarCanvasEntry());
  // The paper suite first (drawing, then the tabletop domains in registry order), then the rest.
  std::stable_partition(all.begin(), all.end(),
                        [](const CatalogEntry& e) { return e.InSuite("paper"); });
  return all;
}

}  // namespace

bool CatalogEntry::InSuite(std::string_view suite) const {
  if (suite == "all") return true;
  return std::find(info.suites.begin(), info.suites.end(), suite) != info.suites.end();
}

const std::vector<CatalogEntry>& Catalog() {
  static const std::vector<CatalogEntry> entries = BuildCatalog();
  return entries;
}

const CatalogEntry* FindEntry(std::string_view name) {
  for (const CatalogEntry& e : Catalog()) {
    if (e.info.name == name) return &e;
  }
  return nullptr;
}

Result<const CatalogEntry*> LookupEntry(std::string_view name) {
  if (const CatalogEntry* e = FindEntry(name)) return e;
  return MakeError(ErrorCode::kNotFound, fmt::format("unknown task '{}' (valid tasks: {})", name,
                                                     fmt::join(CatalogNames(), ", ")));
}

std::vector<std::string> CatalogNames() {
  std::vector<std::string> names;
  for (const CatalogEntry& e : Catalog()) names.push_back(e.info.name);
  return names;
}

std::vector<std::string> SuiteNames() {
  std::vector<std::string> names;
  for (const CatalogEntry& e : Catalog()) {
    for (const std::string& s : e.info.suites) {
      if (std::find(names.begin(), names.end(), s) == names.end()) names.push_back(s);
    }
  }
  names.push_back("all");
  return names;
}

Result<std::vector<const CatalogEntry*>> EntriesInSuite(std::string_view suite) {
  const std::vector<std::string> valid = SuiteNames();
  if (std::find(valid.begin(), valid.end(), suite) == valid.end()) {
    return MakeError(ErrorCode::kNotFound, fmt::format("unknown suite '{}' (valid suites: {})",
                                                       suite, fmt::join(valid, ", ")));
  }
  std::vector<const CatalogEntry*> out;
  for (const CatalogEntry& e : Catalog()) {
    if (e.InSuite(suite)) out.push_back(&e);
  }
  return out;
}

Result<std::unique_ptr<TaskInstance>> MakeInstance(std::string_view name, std::uint64_t seed,
                                                   const InstanceOptions& options) {
  IFL_ASSIGN_OR_RETURN(const CatalogEntry* e, LookupEntry(name));
  return e->instantiate(seed, options);
}

Result<std::unique_ptr<TaskInstance>> LoadInstance(std::string_view name,
                                                   const std::filesystem::path& scene_file,
                                                   const InstanceOptions& options) {
  IFL_ASSIGN_OR_RETURN(const CatalogEntry* e, LookupEntry(name));
  IFL_ASSIGN_OR_RETURN(std::string text, ReadFile(scene_file));
  IFL_ASSIGN_OR_RETURN(Json j, ParseJson(text, scene_file.string()));
  return e->load(j, scene_file.string(), options);
}

}  // namespace ifl::domains
