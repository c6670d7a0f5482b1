#include "cli/bench_slurm_run.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <set>

#include "eval/results_store.h"

namespace ifl::cli {

namespace fs = std::filesystem;

std::string ShellQuote(std::string_view text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

fs::path SlurmBenchRun::ShardStore(int shard) const {
  return dir / fmt::format("shard-{}.sqlite", shard);
}

const SlurmSubmission* SlurmBenchRun::LastSubmission(int shard) const {
  for (auto it = submissions.rbegin(); it != submissions.rend(); ++it) {
    if (std::find(it->shards.begin(), it->shards.end(), shard) != it->shards.end()) return &*it;
  }
  return nullptr;
}

std::string SlurmBenchRun::ShardScriptText() const {
  std::string options;
  for (const auto& arg : bench_args) options += " " + ShellQuote(arg);
  return fmt::format(
      "#!/bin/bash\n"
      "# Written by `instructflow bench submit --slurm` (rewritten by every submission).\n"
      "# Array task i runs shard i/{0} of the grid into {1}/shard-i.sqlite; finished episodes\n"
      "# are skipped, so a rerun completes exactly the missing ones. No secret is written here:\n"
      "# API keys reach the job through the environment (sbatch --export).\n"
      "set -eu\n"
      "i=\"${{SLURM_ARRAY_TASK_ID:?not a Slurm array task}}\"\n"
      "exec {2} bench --shard \"$i/{0}\" --store {3}\"/shard-$i.sqlite\" --no-progress{4}\n",
      shards, dir.string(), ShellQuote(binary), ShellQuote(dir.string()), options);
}

std::string SlurmBenchRun::MergeScriptText() const {
  const std::string d = ShellQuote(dir.string());
  return fmt::format(
      "#!/bin/bash\n"
      "# Written by `instructflow bench submit --slurm`: runs after the shards' array job\n"
      "# (afterany), merges the shard stores that exist into results.sqlite and writes the\n"
      "# report tables to tables.md. Rerunning it is harmless (identical rows count once).\n"
      "set -u\n"
      "inputs=()\n"
      "for i in $(seq 1 {0}); do\n"
      "  if [ -f {1}\"/shard-$i.sqlite\" ]; then inputs+=({1}\"/shard-$i.sqlite\"); fi\n"
      "done\n"
      "if [ ${{#inputs[@]}} -eq 0 ]; then echo \"merge: no shard store in \"{1} >&2; exit 1; fi\n"
      "{2} bench merge {1}/results.sqlite \"${{inputs[@]}}\" || exit $?\n"
      "{2} report tables --store {1}/results.sqlite --tables {3} >{1}/tables.md.partial || exit "
      "$?\n"
      "mv {1}/tables.md.partial {1}/tables.md\n"
      "echo \"merge: wrote \"{1}\"/tables.md\"\n",
      shards, d, ShellQuote(binary), ShellQuote(tables));
}

Json SlurmBenchRun::ToJson() const {
  Json submitted = Json::array();
  for (const auto& s : submissions) {
    submitted.push_back({{"array_job", s.array_job},
                         {"merge_job", s.merge_job},
                         {"shards", s.shards},
                         {"submitted_at", s.submitted_at}});
  }
  return {{"version", 1},
          {"binary", binary},
          {"workdir", workdir},
          {"shards", shards},
          {"bench_args", bench_args},
          {"grid",
           {{"tasks", grid.tasks},
            {"methods", grid.methods},
            {"seeds", grid.seeds},
            {"pose_noise", grid.pose_noise},
            {"feedback_noise", grid.feedback_noise},
            {"sampler", grid.sampler}}},
          {"tables", tables},
          {"submissions", submitted}};
}

Result<SlurmBenchRun> LoadSlurmBenchRun(const fs::path& dir) {
  SlurmBenchRun run;
  run.dir = fs::absolute(dir).lexically_normal();
  const fs::path file = run.ManifestFile();
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    return MakeError(
        ErrorCode::kNotFound,
        fmt::format("{} has no submit.json (not a `bench submit --slurm` folder)", dir.string()));
  }
  IFL_ASSIGN_OR_RETURN(auto json, ReadJsonFile(file));
  const std::string where = file.string();
  IFL_ASSIGN_OR_RETURN(const int version, Field<int>(json, "version", where));
  if (version != 1) {
    return MakeError(ErrorCode::kParse, fmt::format("unknown version {}", version), where);
  }
  IFL_ASSIGN_OR_RETURN(run.binary, Field<std::string>(json, "binary", where));
  IFL_ASSIGN_OR_RETURN(run.workdir, Field<std::string>(json, "workdir", where));
  IFL_ASSIGN_OR_RETURN(run.shards, Field<int>(json, "shards", where));
  if (run.shards < 1) return MakeError(ErrorCode::kParse, "shards must be at least 1", where);
  IFL_ASSIGN_OR_RETURN(run.bench_args, Field<std::vector<std::string>>(json, "bench_args", where));
  IFL_ASSIGN_OR_RETURN(run.tables, Field<std::string>(json, "tables", where));
  IFL_ASSIGN_OR_RETURN(const Json grid, Field<Json>(json, "grid", where));
  const std::string grid_where = where + ": grid";
  IFL_ASSIGN_OR_RETURN(run.grid.tasks, Field<std::string>(grid, "tasks", grid_where));
  IFL_ASSIGN_OR_RETURN(run.grid.methods, Field<std::string>(grid, "methods", grid_where));
  IFL_ASSIGN_OR_RETURN(run.grid.seeds, Field<std::string>(grid, "seeds", grid_where));
  IFL_ASSIGN_OR_RETURN(run.grid.pose_noise, Field<std::string>(grid, "pose_noise", grid_where));
  IFL_ASSIGN_OR_RETURN(run.grid.feedback_noise,
                       Field<std::string>(grid, "feedback_noise", grid_where));
  if (grid.contains("sampler")) {  // absent in submissions of earlier versions: rejection
    IFL_ASSIGN_OR_RETURN(run.grid.sampler, Field<std::string>(grid, "sampler", grid_where));
  }
  IFL_ASSIGN_OR_RETURN(const Json submitted, Field<Json>(json, "submissions", where));
  if (!submitted.is_array()) return MakeError(ErrorCode::kParse, "submissions: not a list", where);
  for (const auto& s : submitted) {
    const std::string s_where = where + ": submission";
    SlurmSubmission submission;
    IFL_ASSIGN_OR_RETURN(submission.array_job, Field<std::string>(s, "array_job", s_where));
    IFL_ASSIGN_OR_RETURN(submission.merge_job, Field<std::string>(s, "merge_job", s_where));
    IFL_ASSIGN_OR_RETURN(submission.shards, Field<std::vector<int>>(s, "shards", s_where));
    IFL_ASSIGN_OR_RETURN(submission.submitted_at, Field<std::string>(s, "submitted_at", s_where));
    run.submissions.push_back(std::move(submission));
  }
  return run;
}

Status SaveSlurmBenchRun(const SlurmBenchRun& run) {
  return WriteFileAtomic(run.ManifestFile(), run.ToJson().dump(2) + "\n");
}

Result<std::size_t> StoredCount(const fs::path& path, const std::vector<eval::EpisodeKey>& keys) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::size_t{0};
  IFL_ASSIGN_OR_RETURN(auto store, eval::ResultsStore::Open(path, /*read_only=*/true));
  IFL_ASSIGN_OR_RETURN(const auto done, store.DoneKeys());
  return static_cast<std::size_t>(
      std::count_if(keys.begin(), keys.end(), [&](const auto& key) { return done.contains(key); }));
}

Result<std::vector<ShardProgress>> ShardProgresses(const SlurmBenchRun& run, const eval::Grid& grid,
                                                   const std::vector<slurm::QueuedJob>* queue) {
  std::vector<ShardProgress> shards;
  for (int i = 1; i <= run.shards; ++i) {
    ShardProgress p;
    p.shard = i;
    const auto keys = grid.Keys(eval::Shard{i, run.shards});
    p.episodes = keys.size();
    IFL_ASSIGN_OR_RETURN(p.stored, StoredCount(run.ShardStore(i), keys));
    if (const auto* submission = run.LastSubmission(i)) {
      p.job = fmt::format("{}_{}", submission->array_job, i);
      if (queue != nullptr) {
        for (const auto& job : *queue) {
          if (job.job == submission->array_job && job.task == i) p.queue_state = job.state;
        }
      }
    }
    if (slurm::IsRunning(p.queue_state)) {
      p.state = "running";
    } else if (slurm::IsActive(p.queue_state)) {
      p.state = "pending";
    } else if (p.missing() == 0) {
      p.state = "done";
    } else {
      p.state = queue == nullptr ? "unknown" : "failed";
    }
    shards.push_back(std::move(p));
  }
  return shards;
}

}  // namespace ifl::cli
