// The host's handle on one sandboxed worker process: spawning it (forked by the worker
// zygote, or fork + exec of instructflow-worker, with a socket on fds 0/3 and a progress
// page), one JSON request at a time with wall-clock deadlines, and killing and reaping it.
// Never throws and never lets a worker's death reach the host (no SIGPIPE, no zombie).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <expected>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/json.h"
#include "program/sandbox_limits.h"
#include "program/worker/progress.h"
#include "program/worker_zygote.h"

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

// A response: its JSON line and the bytes that followed it (its "bytes" field gives their
// number; empty without one).
struct WorkerReply {
  Json header;
  std::string payload;
};

class WorkerProcess {
 public:
  // With a zygote, workers are forked from it (falling back to fork + exec if it cannot be
  // started); without one, every worker is a fresh fork + exec.
  WorkerProcess(std::filesystem::path executable, SandboxLimits limits,
                std::shared_ptr<WorkerZygote> zygote = nullptr);
  ~WorkerProcess();
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  // Starts the worker; does not wait for it to be ready.
  Status Spawn();
  // Waits for the worker's ready line, at most limits.start_timeout from this call (however
  // long ago the worker was spawned: a ready line already sent is always read). A worker that
  // died before it was ready, or did not answer in time, is replaced up to kStartAttempts
  // times in all, with a doubling backoff from kStartBackoff; a worker that answers that it
  // cannot start is not retried.
  Status WaitReady();
  static constexpr int kStartAttempts = 3;
  static constexpr std::chrono::milliseconds kStartBackoff{50};
  // How many workers this handle has waited on for a ready line (1 per start without retries).
  int start_attempts() const { return start_attempts_; }
  bool ready() const { return ready_; }

  // Sends `request` (given an "id") and waits for the response with the same id. A `ground`
  // request times out when one of its calls runs longer than `call_timeout`; any other request
  // when it takes longer than `timeout` in total. On failure the worker has been killed and
  // reaped.
  std::expected<Json, WorkerFailure> Request(Json request, std::chrono::milliseconds timeout);
  // The same with `payload` sent after the request line (its size in "bytes") and the
  // response's payload read after its line. A response longer than kMaxResponseBytes, or
  // whose "bytes" is not a size, is a protocol breach.
  std::expected<WorkerReply, WorkerFailure> Request(Json request, std::string_view payload,
                                                    std::chrono::milliseconds timeout);
  // Kills the worker for a breach of the protocol the caller found in a response (e.g. a
  // payload that does not decode); the failure names the call that was running.
  WorkerFailure Breach(std::string message);
  static constexpr std::size_t kMaxResponseBytes = 512u << 20;

  void Kill();
  bool alive() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  // Resident set size of the worker in bytes (0 if unknown).
  std::uint64_t ResidentBytes() const;
  // Time from Spawn() to the ready line.
  std::chrono::microseconds start_time() const { return start_time_; }
  // Whether the current worker was forked by the zygote (false: fork + exec).
  bool from_zygote() const { return from_zygote_; }

 private:
  // The next line (without its newline), or with `size` the next `size` bytes.
  std::expected<std::string, WorkerFailure> Read(
      std::chrono::steady_clock::time_point hard_deadline, bool per_item,
      std::optional<std::size_t> size = std::nullopt);
  Status SpawnExec(int sv[2], int memfd);
  WorkerFailure Reap(WorkerFailure::What what, std::string message, bool read_item);

  std::filesystem::path executable_;
  SandboxLimits limits_;
  std::shared_ptr<WorkerZygote> zygote_;
  bool from_zygote_ = false;
  pid_t pid_ = -1;
  int fd_ = -1;
  WorkerProgress* progress_ = nullptr;
  std::string buffer_;
  std::uint64_t next_id_ = 1;
  bool ready_ = false;
  int start_attempts_ = 0;
  std::chrono::steady_clock::time_point spawned_at_{};
  std::chrono::microseconds start_time_{0};
};

}  // namespace ifl::program
