// What `run` and `demo` share: options of one episode, building the provider, runtime and
// method, printing the trace, and writing the episode record.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "methods/method_registry.h"

namespace ifl::cli {

struct EpisodeArgs {
  std::string method = "instructflow";
  int max_rounds = 5;
  std::string reasoning = "computed";
  std::int64_t budget = 0;
  int threads = 1;
  std::string out_dir = "runs";
  bool no_record = false;
  bool progress_bar = true;

  // Adds --method, --max-rounds, --reasoning, --budget, --threads, --out.
  void AddOptions(CLI::App& command);
  Result<methods::MethodOptions> ToMethodOptions() const;
  Json ToJson() const;  // the method options, for the transcript's side file
  Status FromJson(const Json& j, std::string_view where);
};

// Runs one episode with `provider_spec` and prints the trace; returns the exit code
// (0 success, 1 goal not reached, 2 error).
int RunEpisodeCommand(const EpisodeArgs& args, const domains::Task& task, std::uint64_t seed,
                      const sim::Scene& scene, const std::string& provider_spec, bool no_cache);

}  // namespace ifl::cli
