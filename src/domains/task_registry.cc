#include "domains/task_registry.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "domains/blocks/blocks_tasks.h"
#include "domains/traps/traps_tasks.h"
#include "domains/ycb/ycb_tasks.h"

namespace ifl::domains {

namespace {

// Each domain contributes its task list here (drawing and YCB add theirs beside blocks).
std::vector<Task> BuildRegistry() {
  std::vector<Task> all;
  for (Task& t : blocks::BlocksTasks()) all.push_back(std::move(t));
  for (Task& t : ycb::YcbTasks()) all.push_back(std::move(t));
  for (Task& t : traps::TrapsTasks()) all.push_back(std::move(t));
  // Stable order: the paper suite first, then the hard suite.
  std::stable_partition(all.begin(), all.end(), [](const Task& t) { return t.suite == "paper"; });
  return all;
}

}  // namespace

const std::vector<Task>& AllTasks() {
  static const std::vector<Task> tasks = BuildRegistry();
  return tasks;
}

const Task* FindTask(std::string_view name) {
  for (const Task& t : AllTasks()) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

Result<const Task*> LookupTask(std::string_view name) {
  if (const Task* t = FindTask(name)) return t;
  return MakeError(ErrorCode::kNotFound, fmt::format("unknown task '{}' (valid tasks: {})", name,
                                                     fmt::join(TaskNames(), ", ")));
}

std::vector<std::string> TaskNames() {
  std::vector<std::string> names;
  for (const Task& t : AllTasks()) names.push_back(t.name);
  return names;
}

std::vector<std::string> TaskNames(std::string_view suite) {
  std::vector<std::string> names;
  for (const Task& t : AllTasks()) {
    if (suite == "all" || t.suite == suite) names.push_back(t.name);
  }
  return names;
}

Result<std::vector<const Task*>> TasksInSuite(std::string_view suite) {
  if (suite != "paper" && suite != "hard" && suite != "traps" && suite != "all") {
    return MakeError(
        ErrorCode::kNotFound,
        fmt::format("unknown suite '{}' (valid suites: paper, hard, traps, all)", suite));
  }
  std::vector<const Task*> tasks;
  for (const Task& t : AllTasks()) {
    if (suite == "all" || t.suite == suite) tasks.push_back(&t);
  }
  return tasks;
}

}  // namespace ifl::domains
