// The host's handle on the worker fork server: one instructflow-worker started with --zygote
// that has initialised CPython and imported numpy once, and forks a new sandboxed worker per
// request (copy-on-write, a few ms instead of a full interpreter start). The host stays the
// parent of every worker (it becomes a child subreaper), so WorkerProcess reaps and kills
// them as before; a dead zygote is restarted on the next request.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <mutex>

#include "core/error.h"
#include "program/sandbox_limits.h"

namespace ifl::program {

class WorkerZygote {
 public:
  WorkerZygote(std::filesystem::path executable, std::chrono::milliseconds start_timeout);
  ~WorkerZygote();
  WorkerZygote(const WorkerZygote&) = delete;
  WorkerZygote& operator=(const WorkerZygote&) = delete;

  // Forks a worker that serves requests on `worker_socket` and reports progress on the page
  // `progress_memfd` (both stay open in the caller) under `limits`. Returns the worker's pid;
  // it is a child of this process. Starts the zygote first if it is not running, and restarts
  // it once if it turns out to be dead.
  Result<pid_t> Fork(int worker_socket, int progress_memfd, const SandboxLimits& limits);

  // Starts the zygote now (otherwise the first Fork does) and waits until it is ready.
  Status Start();
  void Kill();
  // The zygote's pid, or -1 when it is not running.
  pid_t pid() const;
  // How many times a dead zygote was replaced.
  int restarts() const;
  // Resident set size of the zygote in bytes (0 if unknown).
  std::uint64_t ResidentBytes() const;

 private:
  Status StartLocked();
  void KillLocked();
  Result<pid_t> ForkLocked(int worker_socket, int progress_memfd, const SandboxLimits& limits);

  std::filesystem::path executable_;
  std::chrono::milliseconds start_timeout_;
  mutable std::mutex mutex_;
  pid_t pid_ = -1;
  int control_ = -1;
  int restarts_ = 0;
  bool started_once_ = false;
};

}  // namespace ifl::program
