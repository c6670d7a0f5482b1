// The numeric options every command shares, checked on their text before CLI11 converts it:
// a value out of range is a one-line error (exit 2), never silently wrapped, saturated,
// clamped or replaced by a default.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>

namespace ifl::cli {

inline constexpr std::int64_t kMaxBudget = 1'000'000;  // samples per round (the paper: 10,000)
inline constexpr int kMaxThreads = 256;
inline constexpr int kMaxBatch = 10'000;

// Adds the checks to every option of `app`'s subcommands (recursively) named --seed (a whole
// number 0..2^64-1), --budget (0..kMaxBudget; 0 is the task's paper budget), --threads and
// --jobs (1..kMaxThreads), --batch (1..kMaxBatch), --top-k (0..1000) and --noise
// (a finite number >= 0). Call after all commands are added.
void AddNumericChecks(CLI::App& app);

}  // namespace ifl::cli
