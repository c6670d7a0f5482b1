// The run directory of `bench submit --slurm` (docs/scale-out.md): what was submitted
// (submit.json: the grid's options, the shard count, the jobs), the two sbatch scripts, the
// shard stores shard-i.sqlite, the merged store results.sqlite, the report tables.md and the
// jobs' logs (logs/). The scripts and submit.json hold options only, never the environment:
// API keys reach the jobs through it (sbatch --export=ALL).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/bench_grid.h"
#include "cli/slurm_client.h"
#include "core/error.h"
#include "core/json.h"
#include "eval/grid.h"

namespace ifl::cli {

struct SlurmSubmission {
  std::string array_job;  // the shards' array job
  std::string merge_job;  // the merge job that depends on it
  std::vector<int> shards;
  std::string submitted_at;  // UTC, ISO 8601
};

struct SlurmBenchRun {
  std::filesystem::path dir;  // absolute; not stored (the manifest may move with its folder)
  std::string binary;         // the instructflow binary the jobs run
  std::string workdir;        // the jobs' working directory (relative paths in the options)
  int shards = 1;
  std::vector<std::string> bench_args;  // every shard's `bench` options but --shard, --store
  BenchGridSpec grid;
  std::string tables = "paper";  // `report tables --tables` of the merge job
  std::vector<SlurmSubmission> submissions;

  std::filesystem::path ManifestFile() const { return dir / "submit.json"; }
  std::filesystem::path ShardStore(int shard) const;
  std::filesystem::path MergedStore() const { return dir / "results.sqlite"; }
  std::filesystem::path TablesFile() const { return dir / "tables.md"; }
  std::filesystem::path ShardScript() const { return dir / "shards.sbatch"; }
  std::filesystem::path MergeScript() const { return dir / "merge.sbatch"; }
  std::filesystem::path LogDir() const { return dir / "logs"; }

  // The latest submission that ran `shard`, or nullptr.
  const SlurmSubmission* LastSubmission(int shard) const;

  // Array task i: `instructflow bench --shard i/N --store DIR/shard-i.sqlite OPTIONS`.
  std::string ShardScriptText() const;
  // Merges the shard stores that exist into results.sqlite, then writes tables.md.
  std::string MergeScriptText() const;
  Json ToJson() const;
};

// kNotFound when `dir` holds no submit.json.
Result<SlurmBenchRun> LoadSlurmBenchRun(const std::filesystem::path& dir);
Status SaveSlurmBenchRun(const SlurmBenchRun& run);

struct ShardProgress {
  int shard = 0;
  std::size_t episodes = 0;  // the shard's share of the grid
  std::size_t stored = 0;    // of those, in its store
  std::string job;           // "12_3" (array job _ task), empty when never submitted
  std::string queue_state;   // squeue's state, empty when the controller no longer knows it
  // "done" (every episode stored and no job active), "pending", "running", "failed" (the job
  // ended with episodes missing: resubmitting runs it again), or "unknown" (no queue).
  std::string state;
  std::size_t missing() const { return episodes - stored; }
};

// Each shard's progress from its store (opened read-only) and the queue (`queue` nullptr
// when it could not be read).
Result<std::vector<ShardProgress>> ShardProgresses(const SlurmBenchRun& run, const eval::Grid& grid,
                                                   const std::vector<slurm::QueuedJob>* queue);

// How many episodes of `keys` the store at `path` holds (0 when it does not exist).
Result<std::size_t> StoredCount(const std::filesystem::path& path,
                                const std::vector<eval::EpisodeKey>& keys);

// `text` quoted for a POSIX shell.
std::string ShellQuote(std::string_view text);

}  // namespace ifl::cli
