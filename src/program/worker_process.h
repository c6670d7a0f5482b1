// The host's handle on one sandboxed worker process: spawning it (fork + exec of
// instructflow-worker with a socket on fds 0/3 and a progress page), one JSON request at a
// time with wall-clock deadlines, and killing and reaping it. Never throws and never lets a
// worker's death reach the host (no SIGPIPE, no zombie).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <expected>
#include <filesystem>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/json.h"
#include "program/sandbox_limits.h"
#include "program/worker/progress.h"

namespace ifl::program {

// Where the worker executable is: $IFL_WORKER if set, else instructflow-worker next to the
// running binary, else the path the build configured.
Result<std::filesystem::path> FindWorkerExecutable();

struct WorkerFailure {
  enum class What { kTimeout, kDied, kProtocol } what = What::kDied;
  std::string message;
  // For a `ground` request: the index (the request's "first" + position) of the call that was
  // running when the worker was stopped or died.
  std::optional<std::uint64_t> item;
};

class WorkerProcess {
 public:
  WorkerProcess(std::filesystem::path executable, SandboxLimits limits);
  ~WorkerProcess();
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  // Forks and execs the worker; does not wait for it to be ready.
  Status Spawn();
  // Waits for the worker's ready line (at most limits.start_timeout after Spawn()).
  Status WaitReady();
  bool ready() const { return ready_; }

  // Sends `request` (given an "id") and waits for the response with the same id. A `ground`
  // request times out when one of its calls runs longer than `call_timeout`; any other request
  // when it takes longer than `timeout` in total. On failure the worker has been killed and
  // reaped.
  std::expected<Json, WorkerFailure> Request(Json request, std::chrono::milliseconds timeout);

  void Kill();
  bool alive() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  // Resident set size of the worker in bytes (0 if unknown).
  std::uint64_t ResidentBytes() const;
  // Time from Spawn() to the ready line.
  std::chrono::microseconds start_time() const { return start_time_; }

 private:
  std::expected<std::string, WorkerFailure> ReadLine(
      std::chrono::steady_clock::time_point hard_deadline, bool per_item);
  WorkerFailure Reap(WorkerFailure::What what, std::string message, bool read_item);

  std::filesystem::path executable_;
  SandboxLimits limits_;
  pid_t pid_ = -1;
  int fd_ = -1;
  WorkerProgress* progress_ = nullptr;
  std::string buffer_;
  std::uint64_t next_id_ = 1;
  bool ready_ = false;
  std::chrono::steady_clock::time_point spawned_at_{};
  std::chrono::microseconds start_time_{0};
};

}  // namespace ifl::program
