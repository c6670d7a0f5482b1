// Resident memory of a process, read from /proc/<pid>/status (for the runtime's statistics and
// benchmarks: worker and zygote RSS).
#pragma once

#include <sys/types.h>

#include <cstdint>

namespace ifl::program {

// VmRSS of `pid` in bytes; 0 when the process is gone or pid <= 0.
std::uint64_t ResidentBytesOf(pid_t pid);

}  // namespace ifl::program
