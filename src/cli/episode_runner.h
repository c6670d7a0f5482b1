// What `run` and `demo` share: options of one episode, building the provider, runtime and
// method, printing the trace, and writing the episode record.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "domains/task_instance.h"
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
  bool planar = false;  // drawing: the planar twin instead of the paper's embodied one
  std::string ycb_dir;  // YCB: real meshes from this dataset folder
  std::string sampler = "rejection";  // --sampler: rejection, guided or cem (InstructFlow)
  bool vision = false;  // --vision: the first prompt carries pictures of the initial scene

  // Adds --method, --max-rounds, --reasoning, --budget, --threads, --out, --no-record,
  // --planar, --ycb-dir.
  void AddOptions(CLI::App& command);
  Result<methods::MethodOptions> ToMethodOptions() const;
  domains::InstanceOptions ToInstanceOptions() const;
  Json ToJson() const;  // the method options, for the transcript's side file
  Status FromJson(const Json& j, std::string_view where);
  // The options ToJson records, as command-line text: "--method instructflow --max-rounds 5
  // --reasoning computed --budget 0" (and " --planar" when set).
  std::string CommandLineText() const;
};

// The options a transcript's side file records: each ToJson key and its command-line flag.
struct RecordedOption {
  const char* key;
  const char* flag;
};
inline constexpr RecordedOption kRecordedOptions[] = {
    {"method", "--method"}, {"max_rounds", "--max-rounds"}, {"reasoning", "--reasoning"},
    {"budget", "--budget"}, {"planar", "--planar"},         {"vision", "--vision"}};

// Runs one episode with `provider_spec` and prints the trace; returns the exit code
// (0 success, 1 goal not reached, 2 error).
int RunEpisodeCommand(const EpisodeArgs& args, const domains::TaskInstance& instance,
                      std::uint64_t seed, const std::string& provider_spec, bool no_cache);
// The same with a provider already built (`provider_spec` is what the record names).
int RunEpisodeCommand(const EpisodeArgs& args, const domains::TaskInstance& instance,
                      std::uint64_t seed, const std::string& provider_spec,
                      llm::Provider& provider);

}  // namespace ifl::cli
