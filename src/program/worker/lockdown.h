// The operating-system layers of the worker's sandbox, applied by the worker to itself after
// the interpreter has started and before any model code runs: rlimits, an unprivileged uid,
// a private network namespace (best effort) and a seccomp filter.
#pragma once

#include <cstdint>
#include <string>

namespace ifl::program {

struct LockdownOptions {
  std::uint64_t address_space_bytes = 1ull << 30;
  int cpu_seconds = 120;
  int open_files = 16;
  int response_fd = 3;  // the only descriptor that may be written
};

// Empty on success, else what failed. After it returns the process can no longer create
// sockets, processes or threads, execute programs, open files for writing, modify the file
// system, signal other processes, raise its limits, or write to any descriptor but
// `response_fd`.
std::string Lockdown(const LockdownOptions& options);

}  // namespace ifl::program
