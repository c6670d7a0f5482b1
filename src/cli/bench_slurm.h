// `instructflow bench submit --slurm` and `instructflow bench status DIR` (command_bench_slurm.cc):
// subcommands of `bench`, registered by command_bench.cc.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>

namespace ifl::cli {

// Adds `submit` and `status` to `bench` (whose options `submit` reads and forwards).
void AddBenchSlurmCommands(CLI::App& bench);
// The exit code when `submit` or `status` was parsed, else nullopt.
std::optional<int> RunBenchSlurmCommands();

}  // namespace ifl::cli
