// The domain-neutral registry: every task of every domain (blocks, drawing, later YCB) as a
// TaskInfo plus the way to make its TaskInstance from a seed or a scene JSON. The tabletop
// registry (task_registry.h) stays as it is for code that needs a sim::Scene.
// Suites: "paper" (the paper's Table 1 tasks), "hard", each domain's name, and "all".
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "domains/task_instance.h"

namespace ifl::domains {

struct CatalogEntry {
  TaskInfo info;
  const Task* tabletop = nullptr;  // the registry Task (blocks, YCB); null for drawing
  std::function<Result<std::unique_ptr<TaskInstance>>(std::uint64_t seed,
                                                      const InstanceOptions& options)>
      instantiate;
  // `where` prefixes located errors (a file name or "scene").
  std::function<Result<std::unique_ptr<TaskInstance>>(const Json& scene, std::string_view where,
                                                      const InstanceOptions& options)>
      load;

  bool InSuite(std::string_view suite) const;
};

// Every task, in order: the paper suite (drawing, then blocks), then the hard suite.
const std::vector<CatalogEntry>& Catalog();
const CatalogEntry* FindEntry(std::string_view name);
// Unknown names are an error listing the valid ones.
Result<const CatalogEntry*> LookupEntry(std::string_view name);
std::vector<std::string> CatalogNames();
// The valid suite names: "paper", "hard", the domain names, "all".
std::vector<std::string> SuiteNames();
// An unknown suite is an error naming the valid ones.
Result<std::vector<const CatalogEntry*>> EntriesInSuite(std::string_view suite);

// The instance of task `name` for episode `seed`.
Result<std::unique_ptr<TaskInstance>> MakeInstance(std::string_view name, std::uint64_t seed,
                                                   const InstanceOptions& options = {});
// The instance of task `name` on a scene file (blocks: scene_json.h format; drawing:
// TurtleState JSON), errors located in the file.
Result<std::unique_ptr<TaskInstance>> LoadInstance(std::string_view name,
                                                   const std::filesystem::path& scene_file,
                                                   const InstanceOptions& options = {});

}  // namespace ifl::domains
