// The page of shared memory through which the worker tells the host which call of a batch it
// is running, so a hanging call is found (and skipped) without a syscall per call.
#pragma once

#include <atomic>
#include <cstdint>

namespace ifl::program {

struct WorkerProgress {
  std::atomic<std::uint64_t> request_id{0};  // id of the request being served
  std::atomic<std::uint64_t> item{0};        // index of the call being run in that request
  std::atomic<std::uint64_t> ticks{0};       // incremented when a call starts
};

// File descriptors of the worker: requests in on 0, responses out on 3, the progress memfd on
// 4 (closed by the worker once mapped). 1 and 2 are /dev/null.
inline constexpr int kWorkerRequestFd = 0;
inline constexpr int kWorkerResponseFd = 3;
inline constexpr int kWorkerProgressFd = 4;

}  // namespace ifl::program
