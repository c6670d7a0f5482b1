#include "cli/bench_grid.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include "domains/task_catalog.h"

namespace ifl::cli {

Result<std::vector<std::string>> SelectBenchTasks(std::string_view spec) {
  if (spec == "all") return domains::CatalogNames();
  for (const auto& suite : domains::SuiteNames()) {
    if (suite != spec) continue;
    IFL_ASSIGN_OR_RETURN(auto entries, domains::EntriesInSuite(spec));
    std::vector<std::string> names;
    for (const auto* e : entries) names.push_back(e->info.name);
    return names;
  }
  IFL_ASSIGN_OR_RETURN(auto names, eval::ParseNameList(spec, "task"));
  for (const auto& name : names) {
    if (auto found = domains::LookupEntry(name); !found) {
      return MakeError(ErrorCode::kNotFound,
                       fmt::format("--tasks: {} (or a suite: {})", found.error().message,
                                   fmt::join(domains::SuiteNames(), ", ")));
    }
  }
  return names;
}

Result<eval::Grid> MakeBenchGrid(const BenchGridSpec& spec) {
  eval::Grid grid;
  IFL_ASSIGN_OR_RETURN(grid.tasks, SelectBenchTasks(spec.tasks));
  IFL_ASSIGN_OR_RETURN(grid.methods, eval::ParseNameList(spec.methods, "method"));
  IFL_ASSIGN_OR_RETURN(grid.seeds, eval::ParseSeeds(spec.seeds));
  IFL_ASSIGN_OR_RETURN(auto sigmas, eval::ParsePoseNoise(spec.pose_noise));
  IFL_ASSIGN_OR_RETURN(auto kinds, eval::ParseFeedbackNoiseList(spec.feedback_noise));
  grid.conditions = eval::NoiseConditions(sigmas, kinds);
  return grid;
}

}  // namespace ifl::cli
