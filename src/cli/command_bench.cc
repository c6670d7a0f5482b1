// `instructflow bench`: runs a grid of episodes (tasks × methods × noise conditions × seeds)
// into a resumable results store (docs/bench.md).
//   instructflow bench --tasks all|SUITE|LIST --methods LIST --seeds 1-10 --llm SPEC
//                      [--jobs N] [--llm-concurrency N] [--store results.sqlite] [--shard i/N]
//                      [--pose-noise SIGMA[,SIGMA...]] [--feedback-noise KIND[,KIND...]]
//                      [--budget N] [--max-rounds K] [--no-cache] [--planar] [--ycb-dir DIR]
// Finished episodes are skipped; an episode that could not run (an infrastructure error or
// a failing model provider) is not stored, is listed at the end, and is retried by the next
// run. Exit code 0 when every episode of the grid is stored, 1 when some could not run, 2 on
// bad input.
// `instructflow bench merge`: combines the results stores of several shards or machines.
//   instructflow bench merge OUT IN...
// `instructflow bench import`: stores episode record files (e.g. runs/*.json of `run`).
//   instructflow bench import STORE RECORD.json...
// Rows of the same episode with identical records count once; different records for the
// same episode are conflicts: the record whose JSON text is smallest is kept (the same
// whatever the input order) and each conflict is printed. Exit code 0 (conflicts included),
// 2 on bad input.
// `instructflow bench submit --slurm` and `bench status DIR` (a grid as a Slurm array job):
// command_bench_slurm.cc.
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "agents/planner.h"
#include "ccsp/guided_strategy.h"
#include "cli/bench_grid.h"
#include "cli/bench_slurm.h"
#include "cli/commands.h"
#include "cli/twin_option.h"
#include "core/check.h"
#include "core/json.h"
#include "core/rng.h"
#include "domains/task_catalog.h"
#include "eval/episode_summary.h"
#include "eval/feedback_noise.h"
#include "eval/grid.h"
#include "eval/results_store.h"
#include "eval/runner.h"
#include "llm/limited_provider.h"
#include "llm/provider_factory.h"
#include "llm/resume_provider.h"
#include "methods/method_registry.h"
#include "methods/task_file.h"
#include "program/python_program.h"

namespace ifl::cli {

namespace {

// Where an episode of the store keeps its answers while it runs:
// STORE.transcripts/<task>_<method>_<seed>[_<condition>]-<hash>.jsonl.
std::filesystem::path BenchTranscriptPath(const std::string& store, const eval::EpisodeKey& key) {
  std::string name = key.ToString();
  for (char& c : name) {
    const bool plain = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-';
    if (!plain) c = '_';
  }
  return std::filesystem::path(store + ".transcripts") /
         fmt::format("{}-{:08x}.jsonl", name, key.StableHash() & 0xffffffffu);
}

struct BenchArgs {
  CLI::App* merge = nullptr;
  CLI::App* import = nullptr;
  std::string out;
  std::vector<std::string> inputs;
  std::string store;
  std::vector<std::string> records;
  // The grid run (`bench` without a subcommand).
  std::string tasks = "paper";
  std::string methods;
  std::string sampler = "rejection";
  std::string seeds = "1-10";
  std::string llm;
  int jobs = 1;
  int llm_concurrency = 0;
  std::string run_store = "results.sqlite";
  std::string store_config = "match";
  std::string shard;
  std::string pose_noise = "0";
  std::string feedback_noise = "none";
  std::int64_t budget = 0;
  int max_rounds = 5;
  std::string reasoning = "computed";
  bool no_cache = false;
  bool planar = false;  // drawing: the planar twin instead of the embodied one
  std::string ycb_dir;
  int max_errors = 0;
  bool no_progress = false;
};

BenchArgs& ParsedBenchArgs() {
  static BenchArgs args;
  return args;
}

int RunMerge() {
  const BenchArgs& args = ParsedBenchArgs();
  std::vector<std::filesystem::path> inputs(args.inputs.begin(), args.inputs.end());
  auto report = eval::MergeStores(args.out, inputs);
  if (!report) return Fail(report.error().ToString());
  for (const auto& line : report->conflicts) fmt::print(stderr, "conflict: {}\n", line);
  fmt::print("merged {} store{} into {}: {} new, {} identical, {} conflict{}\n", inputs.size(),
             inputs.size() == 1 ? "" : "s", args.out, report->inserted, report->identical,
             report->conflicts.size(), report->conflicts.size() == 1 ? "" : "s");
  return 0;
}

// Every file is checked before anything is written, so a bad file stores nothing.
int RunImport() {
  const BenchArgs& args = ParsedBenchArgs();
  std::vector<std::pair<eval::EpisodeSummary, Json>> episodes;
  for (const auto& file : args.records) {
    auto record = ReadJsonFile(file);
    if (!record) return Fail(record.error().ToString());
    auto summary = eval::SummaryFromRecord(*record, file);
    if (!summary) return Fail(summary.error().ToString());
    episodes.emplace_back(std::move(*summary), std::move(*record));
  }
  auto store = eval::ResultsStore::Open(args.store);
  if (!store) return Fail(store.error().ToString());
  int inserted = 0, identical = 0, conflicts = 0;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const auto& [summary, record] = episodes[i];
    auto outcome = store->Insert(summary, record, eval::OnConflict::kKeepSmallest);
    if (!outcome) return Fail(outcome.error().ToString());
    switch (*outcome) {
      case eval::InsertOutcome::kInserted:
        ++inserted;
        break;
      case eval::InsertOutcome::kIdentical:
        ++identical;
        break;
      case eval::InsertOutcome::kConflict:
      case eval::InsertOutcome::kReplaced:
        ++conflicts;
        fmt::print(stderr,
                   "conflict: {} is stored with another record; kept {} (the smaller JSON text)\n",
                   summary.key.ToString(),
                   *outcome == eval::InsertOutcome::kReplaced ? args.records[i]
                                                              : std::string("the stored one"));
        break;
    }
  }
  fmt::print("imported {} record{} into {}: {} new, {} identical, {} conflict{}\n", episodes.size(),
             episodes.size() == 1 ? "" : "s", args.store, inserted, identical, conflicts,
             conflicts == 1 ? "" : "s");
  return 0;
}

// The streams the noise transforms draw from, derived from the episode seed, so a noisy run
// is reproducible at any --jobs. The pose stream does not depend on sigma: the same seed at
// sigma 0.01 and 0.02 draws the same standard normals (scaled), which makes the rows of
// Table 3 differ by the noise level only (common random numbers).
constexpr std::uint64_t kPoseNoiseStream = 0x9053;
constexpr std::uint64_t kFeedbackNoiseStream = 0xFEED;

// One program runtime (and so one worker zygote) per job: an episode borrows a free one.
class RuntimePool {
 public:
  class Lease {
   public:
    Lease(RuntimePool& pool, std::unique_ptr<program::ProgramRuntime> runtime)
        : pool_(&pool), runtime_(std::move(runtime)) {}
    Lease(Lease&&) = default;
    ~Lease() {
      if (runtime_) pool_->Return(std::move(runtime_));
    }
    program::ProgramRuntime& get() { return *runtime_; }

   private:
    RuntimePool* pool_;
    std::unique_ptr<program::ProgramRuntime> runtime_;
  };

  Lease Acquire() {
    std::lock_guard lock(mutex_);
    if (free_.empty()) return Lease(*this, std::make_unique<program::ProgramRuntime>());
    auto runtime = std::move(free_.back());
    free_.pop_back();
    return Lease(*this, std::move(runtime));
  }

 private:
  void Return(std::unique_ptr<program::ProgramRuntime> runtime) {
    std::lock_guard lock(mutex_);
    free_.push_back(std::move(runtime));
  }

  std::mutex mutex_;
  std::vector<std::unique_ptr<program::ProgramRuntime>> free_;
};

// The object ids of an instance's scene ("object_0", ...): the pool wrong ids are drawn from.
std::vector<std::string> SceneIds(const domains::TaskInstance& instance) {
  std::vector<std::string> ids;
  const OrderedJson scene = instance.SceneJson();
  if (!scene.is_object() || !scene.contains("objects") || !scene["objects"].is_array()) return ids;
  for (const auto& object : scene["objects"]) {
    if (object.is_object() && object.contains("name") && object["name"].is_string()) {
      ids.push_back(object["name"].get<std::string>());
    }
  }
  return ids;
}

int RunBench() {
  const BenchArgs& args = ParsedBenchArgs();
  if (args.methods.empty()) return Fail("bench: --methods is required (e.g. instructflow)");
  if (args.jobs < 1) return Fail("bench: --jobs must be at least 1");
  if (args.llm_concurrency < 0) return Fail("bench: --llm-concurrency must be 0 or more");
  if (args.max_rounds < 0) return Fail("bench: --max-rounds must be 0 or more");
  if (args.budget < 0) return Fail("bench: --budget must be 0 or more");
  auto spec = llm::ResolveSpec(args.llm, "");
  if (!spec) return Fail(spec.error().ToString());

  auto grid = MakeBenchGrid({.tasks = args.tasks,
                             .methods = args.methods,
                             .seeds = args.seeds,
                             .pose_noise = args.pose_noise,
                             .feedback_noise = args.feedback_noise,
                             .sampler = args.sampler});
  if (!grid) return Fail(grid.error().ToString());
  eval::Shard shard;
  if (!args.shard.empty()) {
    auto parsed = eval::ParseShard(args.shard);
    if (!parsed) return Fail(parsed.error().ToString());
    shard = *parsed;
  }

  methods::MethodOptions method_options;
  auto reasoning = agents::ParseReasoningMode(args.reasoning);
  if (!reasoning) return Fail(reasoning.error().ToString());
  method_options.instructflow.reasoning = *reasoning;
  method_options.instructflow.max_feedback_rounds = args.max_rounds;
  method_options.instructflow.budget = args.budget;
  method_options.instructflow.threads = 1;  // episodes run in parallel instead
  for (const auto& name : grid->methods) {
    // An unknown method is an error before anything runs.
    if (auto method = methods::MakeMethod(name, method_options); !method) {
      return Fail(method.error().ToString());
    }
  }
  const domains::InstanceOptions instance_options =
      WithTwin({.ycb_mesh_dir = args.ycb_dir}, args.planar);
  // What the record keeps of this run's configuration (not part of the key).
  const Json bench_options = {{"llm", *spec},
                              {"max_rounds", args.max_rounds},
                              {"budget", args.budget},
                              {"reasoning", args.reasoning},
                              {"sampler", args.sampler},
                              {"embodied", !args.planar},
                              {"ycb_dir", args.ycb_dir}};

  auto config_mode = eval::ParseStoreConfigMode(args.store_config);
  if (!config_mode) return Fail("bench: " + config_mode.error().ToString());
  auto store = eval::ResultsStore::Open(args.run_store);
  if (!store) return Fail(store.error().ToString());
  // The store's configuration: what the record keeps of the options, and the version; not the
  // sampler, which is part of the episode key (one store holds both samplers' episodes).
  Json configuration = bench_options;
  configuration.erase("sampler");
  configuration["version"] = kInstructflowVersion;
  if (auto adopted = eval::AdoptConfiguration(*store, configuration, *config_mode); !adopted) {
    return Fail("bench: " + adopted.error().ToString());
  }
  const auto keys = grid->Keys(shard);
  // A replay needs no transcript: its answers are a file already.
  const bool keep_transcripts = !spec->starts_with("replay:");
  // Transcripts of episodes stored since they were written (a kill between the store's commit
  // and the removal) are finished: removed, so they cannot resume anything.
  if (keep_transcripts) {
    auto done = store->DoneKeys();
    if (!done) return Fail(done.error().ToString());
    for (const eval::EpisodeKey& key : keys) {
      std::error_code ec;
      if (done->contains(key)) std::filesystem::remove(BenchTranscriptPath(args.run_store, key), ec);
    }
  }

  RuntimePool runtimes;
  llm::ProviderOptions provider_options;
  provider_options.cache = !args.no_cache;
  const std::string llm_spec = *spec;

  auto run = [&](const eval::EpisodeKey& key, const eval::EpisodeEnv& env) -> Result<Json> {
    const auto seed = static_cast<std::uint64_t>(key.seed);
    std::unique_ptr<domains::TaskInstance> truth;
    if (auto file = BenchTaskFiles().find(key.task); file != BenchTaskFiles().end()) {
      // An own task: judged by its predicates, else by the planning model as judge.
      IFL_ASSIGN_OR_RETURN(auto judge, llm::MakeProvider(llm_spec, provider_options));
      IFL_ASSIGN_OR_RETURN(truth,
                           methods::MakeTaskFileInstance(file->second, seed, instance_options,
                                                         std::move(judge), llm_spec));
    } else {
      IFL_ASSIGN_OR_RETURN(truth, domains::MakeInstance(key.task, seed, instance_options));
    }
    std::unique_ptr<domains::TaskInstance> noisy;
    if (key.noise.pose_sigma > 0.0) {
      Rng rng = Rng::Derive({seed, kPoseNoiseStream});
      noisy = truth->WithObservationNoise(key.noise.pose_sigma, rng);
    }
    const domains::TaskInstance& instance = noisy ? *noisy : *truth;
    IFL_ASSIGN_OR_RETURN(auto method, methods::MakeMethod(key.method, method_options));
    // The episode's answers go to a transcript beside the store as they arrive; an episode that
    // was interrupted (killed, or its provider failed) resumes from it: the answers already
    // paid for are replayed, and the live model is asked only from the first missing one.
    const std::filesystem::path transcript = BenchTranscriptPath(args.run_store, key);
    std::shared_ptr<llm::Provider> base;
    if (!keep_transcripts) {
      IFL_ASSIGN_OR_RETURN(base, llm::MakeProvider(llm_spec, provider_options));
    } else if (std::error_code ec; std::filesystem::exists(transcript, ec)) {
      IFL_ASSIGN_OR_RETURN(base, llm::OpenResumed(transcript, llm_spec, provider_options));
    } else {
      std::filesystem::create_directories(transcript.parent_path(), ec);
      IFL_ASSIGN_OR_RETURN(base, llm::MakeProvider(fmt::format("record:{}={}", transcript.string(),
                                                               llm_spec),
                                                   provider_options));
    }
    // Every call holds a slot of the runner's LLM limit, shared by all episodes
    // (--llm-concurrency; cache hits hold it for the lookup only).
    IFL_CHECK(env.llm_limit != nullptr, "the runner passes every episode its LLM limit");
    llm::LimitedProvider provider(std::move(base), *env.llm_limit);
    auto runtime = runtimes.Acquire();

    methods::MethodServices services;
    services.provider = &provider;
    services.runtime = &runtime.get();
    if (key.noise.feedback != eval::FeedbackNoise::kNone) {
      const eval::FeedbackNoiseOptions noise{.mode = key.noise.feedback, .rate = 1.0};
      services.perturb_feedback = [noise, seed, ids = SceneIds(*truth)](std::string_view text,
                                                                        int round) {
        Rng rng = Rng::Derive({seed, static_cast<std::uint64_t>(round), kFeedbackNoiseStream});
        return eval::ApplyFeedbackNoise(text, noise, ids, rng);
      };
    }
    methods::EpisodeSpec episode;
    episode.instance = &instance;
    episode.seed = seed;
    episode.llm_spec = llm_spec;
    IFL_ASSIGN_OR_RETURN(auto outcome, method->RunEpisode(episode, services));
    if (outcome.status == "llm_error") {
      // The provider failed (a network error, a replay miss): that says nothing about the
      // method, so the episode is not stored and the next run retries it.
      return MakeError(ErrorCode::kUnavailable,
                       fmt::format("the model provider failed: {}", outcome.reason));
    }
    Json record = std::move(outcome.record);
    record["bench"] = bench_options;
    if (const auto* resumed = dynamic_cast<const llm::ResumeProvider*>(base.get())) {
      record["bench"]["resumed_answers"] = resumed->replayed();
    }
    return record;
  };

  fmt::print(stderr,
             "bench: {} episode{} in the grid{} (tasks {} × methods {} × noise conditions {} × "
             "seeds {}), store {}\n",
             keys.size(), keys.size() == 1 ? "" : "s",
             args.shard.empty() ? "" : fmt::format(" shard {}/{}", shard.index, shard.count),
             grid->tasks.size(), grid->methods.size(), grid->conditions.size(), grid->seeds.size(),
             args.run_store);
  eval::RunnerOptions runner_options{.jobs = args.jobs,
                                     .llm_concurrency = args.llm_concurrency,
                                     .progress = args.no_progress ? nullptr : stderr,
                                     .max_errors = args.max_errors,
                                     .on_stored = [&](const eval::EpisodeKey& key) {
                                       if (!keep_transcripts) return;
                                       std::error_code ec;
                                       std::filesystem::remove(
                                           BenchTranscriptPath(args.run_store, key), ec);
                                     }};
  auto report = eval::RunGrid(keys, *store, run, runner_options);
  if (!report) return Fail(report.error().ToString());
  fmt::print("bench: {} stored ({} successful), {} already in {}, {} could not run{}\n",
             report->stored, report->successes, report->skipped, args.run_store,
             report->failures.size(),
             report->conflicts > 0
                 ? fmt::format(", {} stored concurrently with another record", report->conflicts)
                 : "");
  if (!report->failures.empty()) {
    fmt::print("Not stored (a rerun retries them):\n");
    for (const auto& failure : report->failures) {
      // The error names its episode (the runner adds the key as context).
      fmt::print("  {}\n", failure.error.ToString());
    }
  }
  const long long missing = static_cast<long long>(keys.size()) - report->stored - report->skipped;
  const long long not_started = missing - static_cast<long long>(report->failures.size());
  if (not_started > 0) {
    fmt::print("{} episode{} not started: --max-errors {} was reached\n", not_started,
               not_started == 1 ? "" : "s", args.max_errors);
  }
  return missing == 0 ? 0 : 1;
}

}  // namespace

Command BenchCommand() {
  return Command{
      "bench",
      [](CLI::App& app) {
        BenchArgs& args = ParsedBenchArgs();
        CLI::App* bench = app.add_subcommand(
            "bench",
            "Run a benchmark grid into a resumable results store (or merge/import "
            "stores)");
        bench->require_subcommand(0, 1);
        bench
            ->add_option("--tasks", args.tasks,
                         "all, a suite (paper, hard, blocks, drawing, ycb) or a "
                         "comma list of tasks and task files (examples/tasks/*.toml)")
            ->capture_default_str();
        bench->add_option("--methods", args.methods,
                          "comma list of methods (e.g. instructflow,instructflow-guided,proc3s)");
        bench
            ->add_option("--sampler", args.sampler,
                         "CCSP sampler of the InstructFlow methods (rejection, guided, cem); "
                         "part of the store key")
            ->capture_default_str();
        bench->add_option("--seeds", args.seeds, "1-10, 1,3,5 or 1-3,7")->capture_default_str();
        bench->add_option("--llm", args.llm,
                          "provider spec (openai:MODEL[@URL], command:CMD, ...; "
                          "default $INSTRUCTFLOW_LLM)");
        bench->add_option("--jobs", args.jobs, "episodes run in parallel")->capture_default_str();
        bench
            ->add_option("--llm-concurrency", args.llm_concurrency,
                         "model requests in flight across all jobs (0: no limit)")
            ->capture_default_str();
        bench->add_option("--store", args.run_store, "results store (SQLite)")
            ->capture_default_str();
        bench
            ->add_option("--store-config", args.store_config,
                         "match: the store's recorded configuration (model, budget, rounds, "
                         "reasoning, twin, version) must be this run's; new: the store must hold "
                         "no episodes; extend: also record options the store does not have yet")
            ->capture_default_str();
        bench->add_option("--shard", args.shard, "i/N: run only this machine's share of the grid");
        bench
            ->add_option("--pose-noise", args.pose_noise,
                         "sigma (m) of Gaussian noise on observed object positions, "
                         "or a list 0,0.005,0.01,0.02 (Table 3)")
            ->capture_default_str();
        bench
            ->add_option("--feedback-noise", args.feedback_noise,
                         "none, incorrect or incomplete, or a list (Table 4)")
            ->capture_default_str();
        bench
            ->add_option("--budget", args.budget,
                         "CCSP samples per round (0: the task's paper budget)")
            ->capture_default_str();
        bench->add_option("--max-rounds", args.max_rounds, "feedback rounds")
            ->capture_default_str();
        bench->add_option("--reasoning", args.reasoning, "computed or llm")->capture_default_str();
        bench->add_flag("--no-cache", args.no_cache, "do not use the response cache");
        AddPlanarFlag(*bench, args.planar);
        bench->add_option("--ycb-dir", args.ycb_dir,
                          "YCB objects from the real meshes under this folder");
        bench->add_option("--max-errors", args.max_errors,
                          "stop starting episodes after this many could not run "
                          "(0: never)");
        bench->add_flag("--no-progress", args.no_progress, "no progress line");
        args.merge = bench->add_subcommand(
            "merge", "Merge results stores (shards) into OUT (created when absent)");
        args.merge->add_option("OUT", args.out, "Output store")->required();
        args.merge->add_option("IN", args.inputs, "Input stores")
            ->required()
            ->check(CLI::ExistingFile);
        args.import =
            bench->add_subcommand("import", "Store episode record files (created when absent)");
        args.import->add_option("STORE", args.store, "Results store")->required();
        args.import->add_option("RECORD", args.records, "Episode record JSON files")
            ->required()
            ->check(CLI::ExistingFile);
        AddBenchSlurmCommands(*bench);
      },
      [] {
        if (ParsedBenchArgs().merge->parsed()) return RunMerge();
        if (ParsedBenchArgs().import->parsed()) return RunImport();
        if (auto code = RunBenchSlurmCommands()) return *code;
        return RunBench();
      }};
}

}  // namespace ifl::cli
