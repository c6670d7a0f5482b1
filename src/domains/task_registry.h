// The registry of every task of every domain, looked up by name ("unstack") or by suite
// ("paper", "hard", "traps", "all"). Task order is stable: the paper's tasks first, then the hard
// suite, each in the order the domain lists them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "domains/task.h"

namespace ifl::domains {

// Every registered task, in registry order.
const std::vector<Task>& AllTasks();

// The task called `name`, or nullptr.
const Task* FindTask(std::string_view name);

// Like FindTask, but an unknown name is an error listing the valid names.
Result<const Task*> LookupTask(std::string_view name);

// Names of every task, or of one suite.
std::vector<std::string> TaskNames();
std::vector<std::string> TaskNames(std::string_view suite);

// The suites: "paper", "hard", "traps", "all". An unknown suite is an error naming the valid ones.
Result<std::vector<const Task*>> TasksInSuite(std::string_view suite);

}  // namespace ifl::domains
