// `instructflow run`: one episode of a method on a task scene with a model.
//   instructflow run --task unstack --seed 0 --llm openai:gpt-4o [--out runs/]
//   instructflow run --task unstack --seed 0 --llm exchange:DIR --llm-record FILE
//   instructflow run --resume runs/instructflow-unstack-seed0.json
// The transcript of every answer is kept beside the record (OUT/<record>.transcript.jsonl,
// appended as each answer arrives, or FILE with --llm-record), with FILE.options.json holding
// the method options and the scene, so `demo` can replay it with the same prompts and
// `--resume` can continue an interrupted episode: the answers already paid for are replayed,
// and the model is asked from the first missing one on.
#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/episode_runner.h"
#include "cli/scene_source.h"
#include "domains/task_catalog.h"
#include "llm/provider_factory.h"
#include "llm/replay_provider.h"
#include "llm/resume_provider.h"
#include "methods/episode_record.h"

namespace ifl::cli {

namespace {

struct RunArgs {
  CLI::App* command = nullptr;
  SceneSource source;
  EpisodeArgs episode;
  std::string llm;
  std::string record;
  std::string resume;
  bool no_cache = false;
};

RunArgs& ParsedRunArgs() {
  static RunArgs args;
  return args;
}

// Whether the episode of a kept transcript did not finish: no record beside it, or one that
// ended because the model could not be reached (status llm_error).
bool Interrupted(const std::filesystem::path& transcript) {
  std::string record = transcript.string();
  record.resize(record.size() - std::string_view(".transcript.jsonl").size());
  auto j = ReadJsonFile(record + ".json");
  if (!j || !j->is_object() || !j->contains("result") || !(*j)["result"].is_object()) return true;
  return (*j)["result"].value("status", "") == "llm_error";
}

// The transcript kept beside the record of this episode.
std::filesystem::path DefaultTranscript(const RunArgs& args,
                                        const domains::TaskInstance& instance) {
  std::string name =
      methods::EpisodeFileName(args.episode.method, instance.info().name, args.source.seed);
  name.resize(name.size() - std::string_view(".json").size());
  return std::filesystem::path(args.episode.out_dir) / (name + ".transcript.jsonl");
}

Status WriteOptionsFile(const RunArgs& args, const domains::TaskInstance& instance,
                        const std::string& spec, const std::string& transcript) {
  Json side = args.episode.ToJson();
  side["task"] = args.source.task;
  if (!args.source.goal.empty()) side["goal"] = args.source.goal;
  if (!args.source.predicates.empty()) side["predicates"] = args.source.predicates;
  if (args.source.goal_check != "programmatic") side["goal_check"] = args.source.goal_check;
  side["seed"] = args.source.seed;
  side["llm"] = spec;
  // The scene itself, so a replay does not depend on the scene generator staying the same.
  side["scene"] = Json::parse(instance.SceneJson().dump());
  side["note"] = "options of the run that recorded the transcript beside this file";
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(transcript).parent_path(), ec);
  return WriteFileAtomic(transcript + ".options.json", side.dump(2) + "\n");
}

// run --resume RECORD_OR_TRANSCRIPT: the options and scene of the interrupted run, its
// transcript's answers, then the live model (the same spec unless --llm names another).
int Resume() {
  RunArgs& args = ParsedRunArgs();
  for (const char* flag : {"--task", "--seed", "--scene", "--goal", "--predicate", "--task-file",
                           "--method", "--max-rounds", "--reasoning", "--budget", "--planar",
                           "--llm-record", "--goal-check", "--vision"}) {
    if (args.command->count(flag) > 0) {
      return Fail(
          fmt::format("run --resume takes {} from the interrupted run's options file; "
                      "drop it",
                      flag));
    }
  }
  std::string transcript = args.resume;
  if (!transcript.ends_with(".jsonl")) {
    if (transcript.ends_with(".json")) transcript.resize(transcript.size() - 5);
    transcript += ".transcript.jsonl";
  }
  const std::string options_path = transcript + ".options.json";
  auto side = ReadJsonFile(options_path);
  if (!side) {
    return Fail(fmt::format("run --resume: {} (the options file beside the transcript {})",
                            side.error().ToString(), transcript));
  }
  if (!side->is_object()) return Fail(options_path + ": not a JSON object");
  if (auto ok = args.episode.FromJson(*side, options_path); !ok) return Fail(ok.error().ToString());
  args.source.task = side->value("task", "");
  args.source.seed = side->value("seed", std::uint64_t{0});
  args.source.goal = side->value("goal", "");
  args.source.goal_check = side->value("goal_check", "programmatic");
  if (side->contains("predicates")) {
    for (const Json& p : (*side)["predicates"]) {
      if (!p.is_string()) return Fail(options_path + ": predicates must be strings");
      args.source.predicates.push_back(p.get<std::string>());
    }
  }
  auto spec = llm::ResolveSpec(args.llm.empty() ? side->value("llm", "") : args.llm, "");
  if (!spec) return Fail(spec.error().ToString());
  args.source.default_judge = *spec;
  auto entry = domains::LookupEntry(args.source.task);
  if (!entry) return Fail(entry.error().ToString());
  if (!side->contains("scene")) return Fail(options_path + ": no recorded scene");
  auto instance =
      (*entry)->load((*side)["scene"], options_path + "#/scene", args.episode.ToInstanceOptions());
  if (!instance) return Fail(instance.error().ToString());
  // A SIGKILL during the write of an answer leaves a partial last line: that answer is lost.
  llm::ProviderOptions provider_options;
  provider_options.cache = !args.no_cache;
  std::size_t cut = 0;
  auto resumed = llm::OpenResumed(transcript, *spec, provider_options, &cut);
  if (!resumed) return Fail(resumed.error().ToString());
  const std::shared_ptr<llm::ResumeProvider> shared = std::move(*resumed);
  llm::ResumeProvider& provider = *shared;
  // The judge of an own goal is the planning model: its kept answers are replayed too.
  args.source.default_judge_provider = shared;
  instance = args.source.ApplyGoal(std::move(*instance));
  if (!instance) return Fail(instance.error().ToString());
  const std::size_t paid = provider.kept();
  fmt::print("Resuming {} ({} answer{} kept{}) with {}\n", transcript, paid, paid == 1 ? "" : "s",
             cut > 0 ? ", a partial last line dropped" : "", args.episode.CommandLineText());
  const int code = RunEpisodeCommand(args.episode, **instance, args.source.seed, *spec, provider);
  fmt::print("Resumed: {} answer{} from the transcript, {}\n", provider.replayed(),
             provider.replayed() == 1 ? "" : "s",
             provider.live() ? "then the live model" : "no live call");
  return code;
}

int RunOneEpisode() {
  RunArgs& args = ParsedRunArgs();
  if (!args.resume.empty()) return Resume();
  auto spec = llm::ResolveSpec(args.llm, "");
  // The judge of an own goal is the planning model; with --llm-record its answers go into the
  // same transcript, so `demo` can replay the judged episode.
  if (spec) {
    args.source.default_judge =
        args.record.empty() ? *spec : fmt::format("record:{}={}", args.record, *spec);
  }
  auto instance = args.source.ResolveInstance(args.episode.ToInstanceOptions());
  if (!instance) return Fail(instance.error().ToString());
  if (!spec) return Fail(spec.error().ToString());
  std::string provider_spec = *spec;
  std::string transcript = args.record;
  if (transcript.empty() && !args.episode.no_record && !spec->starts_with("replay:")) {
    const auto kept = DefaultTranscript(args, **instance);
    std::error_code ec;
    if (std::filesystem::exists(kept, ec)) {
      if (Interrupted(kept)) {
        return Fail(
            fmt::format("{} is the transcript of an interrupted episode: continue it "
                        "with run --resume {}, or delete it to start again",
                        kept.string(), kept.string()));
      }
      std::filesystem::remove(kept, ec);  // a finished episode's: this run replaces its record
    }
    transcript = kept.string();
  }
  if (!transcript.empty()) {
    provider_spec = fmt::format("record:{}={}", transcript, *spec);
    if (auto ok = WriteOptionsFile(args, **instance, *spec, transcript); !ok) {
      return Fail(ok.error().ToString());
    }
    // The kept transcript's path depends on the episode's name (an own goal's hash), so the
    // instance was resolved before it was known: resolve it again with the judge recording
    // into it, so that `demo` and `run --resume` replay the judged episode too.
    if (args.record.empty() && args.source.HasOwnGoal()) {
      args.source.default_judge = provider_spec;
      instance = args.source.ResolveInstance(args.episode.ToInstanceOptions());
      if (!instance) return Fail(instance.error().ToString());
    }
  }
  return RunEpisodeCommand(args.episode, **instance, args.source.seed, provider_spec,
                           args.no_cache);
}

}  // namespace

Command RunCommand() {
  return {"run",
          [](CLI::App& app) {
            CLI::App* c = app.add_subcommand("run", "run one planning episode with a model");
            ParsedRunArgs().command = c;
            ParsedRunArgs().source.AddOptions(*c);
            ParsedRunArgs().source.AddGoalOptions(*c);
            ParsedRunArgs().episode.AddOptions(*c);
            c->add_option("--llm", ParsedRunArgs().llm,
                          "provider spec: openai:MODEL[@URL], replay:FILE, record:FILE=SPEC, "
                          "exchange:DIR, command:CMD (default $INSTRUCTFLOW_LLM)");
            c->add_option("--llm-record", ParsedRunArgs().record,
                          "append every model answer to this transcript (JSON lines; default: "
                          "OUT/<record>.transcript.jsonl beside the record)");
            c->add_option("--resume", ParsedRunArgs().resume,
                          "continue an interrupted episode from its record or transcript path: "
                          "replay the answers already paid for, then ask the model");
            c->add_flag("--no-cache", ParsedRunArgs().no_cache, "do not use the response cache");
          },
          RunOneEpisode};
}

}  // namespace ifl::cli
