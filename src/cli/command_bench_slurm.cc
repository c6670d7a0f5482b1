// `instructflow bench submit --slurm`: runs a benchmark grid as a Slurm array job.
//   instructflow bench submit --slurm --dir DIR [--shards N] [--partition P] [--time T]
//                             [--sbatch-arg=A]... [--tables LIST] <bench options>
// Writes DIR/shards.sbatch (array task i runs `bench --shard i/N --store DIR/shard-i.sqlite`
// with the same bench options) and DIR/merge.sbatch, submits the array with sbatch and a merge
// job after it (--dependency=afterany) that merges the shards into DIR/results.sqlite and
// writes DIR/tables.md. Submitting DIR again resubmits only the shards whose job ended with
// episodes missing. The jobs get the submitting environment (--export=ALL): API keys are never
// written to a script, submit.json or a log. Exit code 0 when submitted (or nothing was left
// to submit), 2 on bad input or when sbatch refuses.
// `instructflow bench status DIR`: per shard done / pending / running / failed and its
// missing episodes, from the stores and squeue. Exit code 0 when DIR/results.sqlite holds the
// whole grid, 1 when not (yet), 2 on bad input.
#include <fmt/chrono.h>
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "agents/planner.h"
#include "cli/bench_grid.h"
#include "cli/bench_slurm.h"
#include "cli/bench_slurm_run.h"
#include "cli/commands.h"
#include "cli/slurm_client.h"
#include "llm/provider_factory.h"
#include "methods/method_registry.h"
#include "report/paper_tables.h"

namespace ifl::cli {

namespace {

namespace fs = std::filesystem;

struct SlurmArgs {
  CLI::App* bench = nullptr;
  CLI::App* submit = nullptr;
  CLI::App* status = nullptr;
  bool slurm = false;
  std::string dir;
  int shards = 10;
  std::string partition;
  std::string time;
  std::vector<std::string> sbatch_args;
  std::string tables = "paper";
  std::string status_dir;
};

SlurmArgs& ParsedSlurmArgs() {
  static SlurmArgs args;
  return args;
}

// The bench options not forwarded as given: each shard gets its own --shard and --store, no
// progress line (a log file), and the resolved --llm.
bool Forwarded(const std::string& name) {
  return name != "help" && name != "store" && name != "shard" && name != "no-progress" &&
         name != "llm";
}

std::string Value(const CLI::App& bench, const std::string& name) {
  return bench.get_option("--" + name)->as<std::string>();
}

std::string NowUtc() {
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}",
                     std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now()));
}

std::string GridShape(const eval::Grid& grid) {
  return fmt::format("tasks {} × methods {} × noise conditions {} × seeds {}", grid.tasks.size(),
                     grid.methods.size(), grid.conditions.size(), grid.seeds.size());
}

std::string Plural(std::size_t n, std::string_view word) {
  return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

// The run a new submission describes, from the parsed options; an invalid option is an error
// before anything is written or submitted.
Result<SlurmBenchRun> RunFromOptions(const CLI::App& bench, const SlurmArgs& args) {
  auto bad = [](std::string message) {
    return MakeError(ErrorCode::kInvalidArgument, "bench submit: " + std::move(message));
  };
  if (!args.slurm) return bad("--slurm is required (Slurm is the scheduler supported)");
  if (args.dir.empty()) return bad("--dir DIR is required (the scripts, stores and logs go there)");
  for (const char* name : {"--store", "--shard"}) {
    if (bench.get_option(name)->count() > 0) {
      return bad(
          fmt::format("{} is set per shard (DIR/shard-i.sqlite; merged: "
                      "DIR/results.sqlite)",
                      name));
    }
  }
  for (const auto& a : args.sbatch_args) {
    if (a.starts_with("--array") || a.starts_with("--dependency")) {
      return bad(fmt::format("--sbatch-arg {}: set by bench submit", a));
    }
  }
  SlurmBenchRun run;
  run.dir = fs::absolute(args.dir).lexically_normal();
  run.tables = args.tables;
  run.shards = args.shards;
  run.grid = {.tasks = Value(bench, "tasks"),
              .methods = Value(bench, "methods"),
              .seeds = Value(bench, "seeds"),
              .pose_noise = Value(bench, "pose-noise"),
              .feedback_noise = Value(bench, "feedback-noise"),
              .sampler = Value(bench, "sampler")};
  if (run.grid.methods.empty()) return bad("--methods is required (e.g. instructflow)");
  IFL_ASSIGN_OR_RETURN(const auto grid, MakeBenchGrid(run.grid));
  for (const auto& name : grid.methods) {
    if (auto method = methods::MakeMethod(name, {}); !method)
      return std::unexpected(method.error());
  }
  if (auto reasoning = agents::ParseReasoningMode(Value(bench, "reasoning")); !reasoning) {
    return std::unexpected(reasoning.error());
  }
  if (bench.get_option("--jobs")->as<int>() < 1) return bad("--jobs must be at least 1");
  if (bench.get_option("--llm-concurrency")->as<int>() < 0) {
    return bad("--llm-concurrency must be 0 or more");
  }
  if (bench.get_option("--max-rounds")->as<int>() < 0) return bad("--max-rounds must be 0 or more");
  if (bench.get_option("--budget")->as<std::int64_t>() < 0)
    return bad("--budget must be 0 or more");
  IFL_ASSIGN_OR_RETURN(const auto table_ids, eval::ParseNameList(args.tables, "table"));
  if (auto tables = report::BuildTables({}, table_ids); !tables) {
    return std::unexpected(tables.error());
  }
  if (args.submit->get_option("--shards")->count() == 0) {
    run.shards = static_cast<int>(std::min<std::size_t>(args.shards, grid.size()));
  } else if (args.shards < 1 || static_cast<std::size_t>(args.shards) > grid.size()) {
    return bad(fmt::format("--shards must be between 1 and the grid's {}", grid.size()));
  }
  IFL_ASSIGN_OR_RETURN(const auto spec, llm::ResolveSpec(Value(bench, "llm"), ""));

  std::error_code ec;
  run.binary = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) return MakeError(ErrorCode::kIo, "bench submit: cannot locate the instructflow binary");
  run.workdir = fs::current_path().string();
  run.bench_args.push_back("--llm=" + spec);
  for (const CLI::Option* opt : bench.get_options()) {
    if (opt->count() == 0 || opt->get_lnames().empty()) continue;
    const std::string& name = opt->get_lnames().front();
    if (!Forwarded(name)) continue;
    if (opt->get_expected_max() == 0) {  // a flag
      run.bench_args.push_back("--" + name);
      continue;
    }
    for (const auto& value : opt->results()) run.bench_args.push_back("--" + name + "=" + value);
  }
  return run;
}

void PrintShard(const ShardProgress& p) {
  std::string line =
      fmt::format("shard {}: {}, {}/{} stored", p.shard, p.state, p.stored, p.episodes);
  if (p.missing() > 0) line += fmt::format(", {} missing", p.missing());
  if (!p.job.empty()) {
    line += fmt::format(" (job {} {})", p.job,
                        p.queue_state.empty() ? "no longer in the queue" : p.queue_state);
  }
  fmt::print("{}\n", line);
}

std::vector<std::string> CommonSbatchArgs(const SlurmBenchRun& run, const SlurmArgs& args) {
  std::vector<std::string> common = {"--export=ALL", "--chdir=" + run.workdir};
  if (!args.partition.empty()) common.push_back("--partition=" + args.partition);
  if (!args.time.empty()) common.push_back("--time=" + args.time);
  common.insert(common.end(), args.sbatch_args.begin(), args.sbatch_args.end());
  return common;
}

int RunSubmit() {
  const SlurmArgs& args = ParsedSlurmArgs();
  auto fresh = RunFromOptions(*args.bench, args);
  if (!fresh) return Fail(fresh.error().ToString());
  SlurmBenchRun run = std::move(*fresh);
  const auto grid = *MakeBenchGrid(run.grid);

  std::vector<int> to_submit;
  std::vector<std::string> after;  // jobs of earlier submissions still active
  auto previous = LoadSlurmBenchRun(run.dir);
  if (previous) {
    if (previous->bench_args != run.bench_args) {
      return Fail(fmt::format(
          "bench submit: {} was submitted with other bench options ({}); submit the same "
          "options again, or use a new --dir",
          run.dir.string(), fmt::join(previous->bench_args, " ")));
    }
    if (args.submit->get_option("--shards")->count() > 0 && previous->shards != run.shards) {
      return Fail(fmt::format("bench submit: {} was submitted with --shards {}", run.dir.string(),
                              previous->shards));
    }
    run.shards = previous->shards;
    run.workdir = previous->workdir;  // the options' relative paths mean what they meant
    run.submissions = previous->submissions;
    auto queue = slurm::Queue();
    if (!queue) return Fail("bench submit: cannot read the queue: " + queue.error().ToString());
    auto progress = ShardProgresses(run, grid, &*queue);
    if (!progress) return Fail(progress.error().ToString());
    for (const auto& p : *progress) {
      PrintShard(p);
      if (p.state == "failed" || p.job.empty()) to_submit.push_back(p.shard);
      if (p.state == "pending" || p.state == "running") {
        const auto* s = run.LastSubmission(p.shard);
        if (std::find(after.begin(), after.end(), s->array_job) == after.end()) {
          after.push_back(s->array_job);
        }
      }
    }
    for (const auto& s : run.submissions) {
      for (const auto& job : *queue) {
        if (!s.merge_job.empty() && job.job == s.merge_job && slurm::IsActive(job.state)) {
          after.push_back(s.merge_job);
        }
      }
    }
  } else if (previous.error().code == ErrorCode::kNotFound) {
    for (int i = 1; i <= run.shards; ++i) to_submit.push_back(i);
  } else {
    return Fail(previous.error().ToString());
  }

  fmt::print("bench submit: {} ({}) in {}, {}\n", Plural(grid.size(), "episode"), GridShape(grid),
             Plural(static_cast<std::size_t>(run.shards), "shard"), run.dir.string());
  if (to_submit.empty()) {
    if (!after.empty()) {
      fmt::print("nothing to resubmit: the other shards are queued or running (jobs {})\n",
                 fmt::join(after, ", "));
      return 0;
    }
    auto merged = StoredCount(run.MergedStore(), grid.Keys());
    if (!merged) return Fail(merged.error().ToString());
    if (*merged == grid.size()) {
      fmt::print("nothing to submit: every shard is done and {} holds the whole grid\n",
                 run.MergedStore().string());
      return 0;
    }
  }

  std::error_code ec;
  fs::create_directories(run.LogDir(), ec);
  if (ec)
    return Fail(
        fmt::format("bench submit: cannot create {}: {}", run.LogDir().string(), ec.message()));
  for (const auto& [path, text] : {std::pair{run.ShardScript(), run.ShardScriptText()},
                                   std::pair{run.MergeScript(), run.MergeScriptText()}}) {
    if (auto written = WriteFileAtomic(path, text); !written) {
      return Fail(written.error().ToString());
    }
    fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add, ec);
  }
  const auto common = CommonSbatchArgs(run, args);
  SlurmSubmission submission;
  submission.shards = to_submit;
  submission.submitted_at = NowUtc();
  if (!to_submit.empty()) {
    std::vector<std::string> sbatch = {"--job-name=instructflow-bench",
                                       "--array=" + slurm::ArrayList(to_submit),
                                       "--output=" + (run.LogDir() / "shard-%a-%A.log").string()};
    sbatch.insert(sbatch.end(), common.begin(), common.end());
    auto job = slurm::Submit(sbatch, run.ShardScript());
    if (!job) return Fail("bench submit: " + job.error().ToString());
    submission.array_job = *job;
    after.push_back(*job);
    run.submissions.push_back(submission);
    if (auto saved = SaveSlurmBenchRun(run); !saved) return Fail(saved.error().ToString());
    fmt::print("submitted {} {} as array job {} ({})\n", to_submit.size() == 1 ? "shard" : "shards",
               slurm::ArrayList(to_submit), *job, run.ShardScript().string());
  }
  std::vector<std::string> sbatch = {"--job-name=instructflow-bench-merge",
                                     "--output=" + (run.LogDir() / "merge-%j.log").string()};
  if (!after.empty())
    sbatch.push_back(fmt::format("--dependency=afterany:{}", fmt::join(after, ":")));
  sbatch.insert(sbatch.end(), common.begin(), common.end());
  auto merge = slurm::Submit(sbatch, run.MergeScript());
  if (!merge) return Fail("bench submit: merge job: " + merge.error().ToString());
  if (to_submit.empty()) {
    run.submissions.push_back(submission);
  }
  run.submissions.back().merge_job = *merge;
  if (auto saved = SaveSlurmBenchRun(run); !saved) return Fail(saved.error().ToString());
  fmt::print("submitted merge job {}{}: {} and {}\n", *merge,
             after.empty() ? "" : fmt::format(" (after {})", fmt::join(after, ", ")),
             run.MergedStore().string(), run.TablesFile().string());
  fmt::print("progress: instructflow bench status {}\n", run.dir.string());
  return 0;
}

int RunStatus() {
  auto run = LoadSlurmBenchRun(ParsedSlurmArgs().status_dir);
  if (!run) return Fail(run.error().ToString());
  auto grid = MakeBenchGrid(run->grid);
  if (!grid)
    return Fail(fmt::format("{}: {}", run->ManifestFile().string(), grid.error().ToString()));
  auto queue = slurm::Queue();
  if (!queue) fmt::print("queue: unknown ({})\n", queue.error().ToString());
  auto progress = ShardProgresses(*run, *grid, queue ? &*queue : nullptr);
  if (!progress) return Fail(progress.error().ToString());
  std::size_t stored = 0;
  for (const auto& p : *progress) stored += p.stored;
  fmt::print("{}: {} ({}) in {}: {} stored, {} missing\n", run->dir.string(),
             Plural(grid->size(), "episode"), GridShape(*grid), Plural(progress->size(), "shard"),
             stored, grid->size() - stored);
  for (const auto& p : *progress) PrintShard(p);
  auto merged = StoredCount(run->MergedStore(), grid->Keys());
  if (!merged) return Fail(merged.error().ToString());
  std::string merge_job = "not submitted";
  if (!run->submissions.empty() && !run->submissions.back().merge_job.empty()) {
    merge_job = "job " + run->submissions.back().merge_job;
    std::string state = "no longer in the queue";
    for (const auto& job : queue ? *queue : std::vector<slurm::QueuedJob>{}) {
      if (job.job == run->submissions.back().merge_job) state = job.state;
    }
    merge_job += " " + state;
  }
  fmt::print("merge: {}; {} holds {}/{}\n", merge_job, run->MergedStore().string(), *merged,
             grid->size());
  return *merged == grid->size() ? 0 : 1;
}

}  // namespace

void AddBenchSlurmCommands(CLI::App& bench) {
  SlurmArgs& args = ParsedSlurmArgs();
  args.bench = &bench;
  args.submit = bench.add_subcommand(
      "submit",
      "Submit the grid as a Slurm array job (one task per shard) and a merge job; "
      "again: resubmit the shards with missing episodes");
  args.submit->fallthrough();  // the bench options may follow `submit`
  args.submit->add_flag("--slurm", args.slurm, "submit to Slurm (sbatch)");
  args.submit->add_option("--dir", args.dir,
                          "folder of the scripts, shard stores, logs, merged store");
  args.submit
      ->add_option("--shards", args.shards,
                   "array tasks (shards of the grid; default: 10, at most the grid size)")
      ->capture_default_str();
  args.submit->add_option("--partition", args.partition, "Slurm partition");
  args.submit->add_option("--time", args.time, "time limit of each job (sbatch --time)");
  args.submit->add_option("--sbatch-arg", args.sbatch_args,
                          "extra sbatch option for every job, e.g. --sbatch-arg=--mem=4G");
  args.submit->add_option("--tables", args.tables, "tables the merge job writes (report tables)")
      ->capture_default_str();
  args.status = bench.add_subcommand(
      "status", "Per shard of a submitted grid: done, pending, running, failed, missing episodes");
  args.status->add_option("DIR", args.status_dir, "the --dir of bench submit")->required();
}

std::optional<int> RunBenchSlurmCommands() {
  if (ParsedSlurmArgs().submit->parsed()) return RunSubmit();
  if (ParsedSlurmArgs().status->parsed()) return RunStatus();
  return std::nullopt;
}

}  // namespace ifl::cli
