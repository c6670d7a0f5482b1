// Limits of the sandboxed Python worker: the rlimits it sets on itself and the wall-clock
// deadlines the host enforces. The defaults suit plan programs; tests and the CLI may change
// them.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>

namespace ifl::program {

struct SandboxLimits {
  std::uint64_t address_space_bytes = 1ull << 30;  // RLIMIT_AS (numpy needs ~60 MB virtual)
  int cpu_seconds = 120;  // RLIMIT_CPU over the worker's life (cumulative; a backstop only)
  int open_files = 16;    // RLIMIT_NOFILE
  std::size_t output_bytes = 16 * 1024;             // print() kept per load or per failed call
  std::chrono::milliseconds start_timeout{10'000};  // spawn until the worker is ready
  std::chrono::milliseconds load_timeout{5'000};    // one load (exec + gen_domain)
  std::chrono::milliseconds call_timeout{2'000};    // one gen_plan call (also inside a batch)
};

}  // namespace ifl::program
