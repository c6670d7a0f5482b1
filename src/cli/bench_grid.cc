#include "cli/bench_grid.h"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <glob.h>

#include "ccsp/guided_strategy.h"
#include "domains/task_catalog.h"
#include "methods/method_registry.h"

namespace ifl::cli {

namespace {

// "all", a suite or a comma list of catalog tasks.
Result<std::vector<std::string>> SelectCatalogTasks(std::string_view spec) {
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

// The --tasks items that are task files ("examples/tasks/*.toml", globbed here because the
// shell does not expand a pattern inside a comma list) are loaded into BenchTaskFiles() and
// replaced by their task names; the rest is returned as the comma list of catalog names.
Result<std::vector<std::string>> TakeTaskFiles(std::string_view spec, std::string& rest) {
  std::vector<std::string> names;
  std::vector<std::string> others;
  std::size_t start = 0;
  while (start <= spec.size()) {
    std::size_t comma = spec.find(',', start);
    if (comma == std::string_view::npos) comma = spec.size();
    const std::string item(spec.substr(start, comma - start));
    start = comma + 1;
    if (!item.ends_with(".toml")) {
      if (!item.empty()) others.push_back(item);
      continue;
    }
    std::vector<std::string> paths;
    glob_t g{};
    if (::glob(item.c_str(), 0, nullptr, &g) == 0) {
      for (std::size_t i = 0; i < g.gl_pathc; ++i) paths.emplace_back(g.gl_pathv[i]);
    }
    ::globfree(&g);
    if (paths.empty()) {
      return MakeError(ErrorCode::kNotFound,
                       fmt::format("--tasks: no task file matches '{}'", item));
    }
    for (const std::string& path : paths) {
      IFL_ASSIGN_OR_RETURN(methods::TaskFile file, methods::LoadTaskFile(path));
      if (BenchTaskFiles().contains(file.name) && BenchTaskFiles()[file.name].path != path) {
        return MakeError(ErrorCode::kInvalidArgument,
                         fmt::format("--tasks: task files {} and {} are both named '{}'",
                                     BenchTaskFiles()[file.name].path, path, file.name));
      }
      names.push_back(file.name);
      BenchTaskFiles()[file.name] = std::move(file);
    }
  }
  rest = fmt::format("{}", fmt::join(others, ","));
  return names;
}

}  // namespace

std::map<std::string, methods::TaskFile>& BenchTaskFiles() {
  static std::map<std::string, methods::TaskFile> files;
  return files;
}

Result<std::vector<std::string>> SelectBenchTasks(std::string_view spec) {
  std::string rest;
  IFL_ASSIGN_OR_RETURN(std::vector<std::string> file_tasks, TakeTaskFiles(spec, rest));
  if (file_tasks.empty()) return SelectCatalogTasks(spec);
  std::vector<std::string> names;
  if (!rest.empty()) {
    IFL_ASSIGN_OR_RETURN(names, SelectCatalogTasks(rest));
  }
  names.insert(names.end(), file_tasks.begin(), file_tasks.end());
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
  auto sampler = ccsp::ParseSampler(spec.sampler);
  if (!sampler) {
    return MakeError(ErrorCode::kInvalidArgument, "--sampler: " + sampler.error().message);
  }
  for (std::string& m : grid.methods) {
    if (m.find(methods::kSamplerSuffix) == std::string::npos &&
        (m == "instructflow" || m == "instructflow-guided")) {
      m = methods::MethodKey(m, *sampler);
    }
  }
  return grid;
}

}  // namespace ifl::cli
