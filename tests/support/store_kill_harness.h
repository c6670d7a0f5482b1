// Test helper for "a SIGKILL mid-run loses only the episodes in flight": starts a process
// writing a results store, waits until the store holds some rows, SIGKILLs it (with its
// whole process group, so sandbox workers and provider scripts die too) and reaps it. Used
// by the eval kill test (a fake grid) and the `instructflow bench` CLI test (a real one).
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "eval/results_store.h"

namespace ifl::testing_support {

// Rows in the store now, read through a separate read-only connection (as another process
// would); 0 while the store or its schema does not exist yet.
inline long long StoreRowsNow(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return 0;
  auto store = eval::ResultsStore::Open(path, /*read_only=*/true);
  if (!store) return 0;
  auto n = store->Count();
  return n ? *n : 0;
}

// fork + exec of argv[0] with `argv`, in its own process group; stdout and stderr go to
// `output` (truncated) when given. Returns the child's pid.
inline pid_t StartWriter(const std::vector<std::string>& argv, const std::string& output = {}) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    if (!output.empty()) {
      if (std::FILE* f = std::freopen(output.c_str(), "w", stdout)) dup2(fileno(f), 2);
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  if (pid > 0) setpgid(pid, pid);  // also from the parent: no race with the kill below
  return pid;
}

// Waits (with no time bound on correctness: a generous cap only stops a hung test) until
// the store at `path` holds at least `rows` rows, then SIGKILLs the child's process group
// and reaps the child. Fails the test when the child exits on its own first.
inline void KillWhenStored(pid_t child, const std::filesystem::path& path, long long rows) {
  ASSERT_GT(child, 0);
  for (int i = 0; i < 600000 && StoreRowsNow(path) < rows; ++i) {
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, WNOHANG), 0) << "the writer exited early: " << status;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(kill(-child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "the writer was not killed mid-run (status " << status << ")";
}

}  // namespace ifl::testing_support
