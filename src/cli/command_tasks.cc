// `instructflow tasks`: own task files (TOML, docs/own-tasks.md) beside the catalog.
//   instructflow tasks list [FILE|DIR ...]     catalog tasks, then the task files (default
//                                               examples/tasks)
//   instructflow tasks show FILE [--seed N]    the parsed task and its scene's state text
//   instructflow tasks validate FILE ...       parse and validate; exit 2 at the first error
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>

#include "cli/commands.h"
#include "domains/task_catalog.h"
#include "methods/task_file.h"

namespace ifl::cli {

namespace {

struct TasksArgs {
  CLI::App* list = nullptr;
  CLI::App* show = nullptr;
  CLI::App* validate = nullptr;
  std::vector<std::string> paths;
  std::string file;
  std::uint64_t seed = 1;
};

TasksArgs& ParsedTasksArgs() {
  static TasksArgs args;
  return args;
}

std::vector<std::filesystem::path> TaskFilesIn(const std::vector<std::string>& paths) {
  std::vector<std::filesystem::path> out;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(p, ec)) {
        if (e.path().extension() == ".toml") files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
      out.insert(out.end(), files.begin(), files.end());
    } else {
      out.emplace_back(p);
    }
  }
  return out;
}

int List() {
  fmt::print("Catalog tasks:\n");
  for (const domains::CatalogEntry& e : domains::Catalog()) {
    fmt::print("  {:<16} {:<8} {}\n", e.info.name, e.info.domain, e.info.goal);
  }
  std::vector<std::string> paths = ParsedTasksArgs().paths;
  if (paths.empty() && std::filesystem::is_directory("examples/tasks")) paths = {"examples/tasks"};
  if (paths.empty()) return 0;
  fmt::print("Task files:\n");
  for (const auto& p : TaskFilesIn(paths)) {
    auto t = methods::LoadTaskFile(p);
    if (!t) return Fail(t.error().ToString());
    fmt::print("  {:<16} {:<8} {} ({})\n", t->name, t->domain, t->goal, p.string());
  }
  return 0;
}

int Show() {
  auto t = methods::LoadTaskFile(ParsedTasksArgs().file);
  if (!t) return Fail(t.error().ToString());
  fmt::print("{}\n", t->ToJson().dump(2));
  auto instance = methods::MakeTaskFileInstance(*t, ParsedTasksArgs().seed, {}, nullptr, "none");
  if (!instance) return Fail(instance.error().ToString());
  fmt::print("State (seed {}):\n{}\n", ParsedTasksArgs().seed, (*instance)->StateText());
  return 0;
}

int Validate() {
  for (const auto& p : TaskFilesIn(ParsedTasksArgs().paths)) {
    auto t = methods::LoadTaskFile(p);
    if (!t) return Fail(t.error().ToString());
    auto instance = methods::MakeTaskFileInstance(*t, ParsedTasksArgs().seed, {}, nullptr, "none");
    if (!instance) return Fail(instance.error().ToString());
    fmt::print("{}: ok: task {} ({}), {} predicate{}\n", p.string(), t->name, t->domain,
               t->predicates.size(), t->predicates.size() == 1 ? "" : "s");
  }
  return 0;
}

}  // namespace

Command TasksCommand() {
  return {
      "tasks",
      [](CLI::App& app) {
        CLI::App* c = app.add_subcommand("tasks", "list, show and validate own task files");
        c->require_subcommand(1);
        TasksArgs& a = ParsedTasksArgs();
        a.list = c->add_subcommand("list", "catalog tasks and task files");
        a.list->add_option("PATH", a.paths, "task files or folders (default examples/tasks)");
        a.show = c->add_subcommand("show", "a task file as parsed, with its scene");
        a.show->add_option("FILE", a.file, "task file")->required();
        a.show->add_option("--seed", a.seed, "seed of a generated scene")->capture_default_str();
        a.validate = c->add_subcommand("validate", "parse and validate task files");
        a.validate->add_option("FILE", a.paths, "task files or folders")->required();
        a.validate->add_option("--seed", a.seed, "seed of a generated scene")
            ->capture_default_str();
      },
      [] {
        TasksArgs& a = ParsedTasksArgs();
        if (a.list->parsed()) return List();
        if (a.show->parsed()) return Show();
        return Validate();
      }};
}

}  // namespace ifl::cli
