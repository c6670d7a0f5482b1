// `instructflow demo`: replays a shipped model transcript (data/transcripts/<task>-seed<N>
// .jsonl, recorded from a model with `run --llm-record`) through the live twin and prints the
// same trace as `run`. Needs no model and no network. The options file beside the transcript
// (written by `run --llm-record`) supplies the method options and the recorded scene. A replay
// must send the recorded prompts, so a method option (--method, --max-rounds, --reasoning,
// --budget, --planar) that differs from the recorded one is refused (exit 2); the options used
// are printed before the trace.
//   instructflow demo                  # the default: an InstructFlow repair (tight-row, seed 1)
//   instructflow demo --task pyramid --seed 3   # the own-goal repair (4 feedback rounds)
//   instructflow demo --task unstack --seed 0 [--transcript FILE]
//   instructflow demo --list           # every shipped transcript and its recorded outcome
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "cli/commands.h"
#include "cli/episode_runner.h"
#include "cli/scene_source.h"
#include "core/json.h"
#include "domains/task_catalog.h"

namespace ifl::cli {

namespace {

struct DemoArgs {
  CLI::App* command = nullptr;
  SceneSource source;
  EpisodeArgs episode;
  std::string transcript;
  bool list = false;
};

// The episode `demo` replays when no --task, --seed or --transcript is given: an InstructFlow
// episode on the traps suite that fails in round 0 (the fingers of a centred grasp hit the
// neighbours) and is repaired in round 2, showing the diagnosis, the constraint, the reasoning
// nodes added and the subgoal blocks changed (data/transcripts/README.md).
constexpr const char* kDefaultTask = "tight-row";
constexpr std::uint64_t kDefaultSeed = 1;

DemoArgs& ParsedDemoArgs() {
  static DemoArgs args;
  return args;
}

std::vector<std::string> Shipped() {
  std::vector<std::string> out;
  for (const auto& dir : methods::DataDirectories()) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir + "/transcripts", ec)) {
      if (e.path().extension() == ".jsonl") out.push_back(e.path().stem().string());
    }
    if (!out.empty()) break;
  }
  std::sort(out.begin(), out.end());
  return out;
}

// "--budget 3", "--planar" or "no --planar": how `value` of `flag` reads on a command line.
std::string FlagText(const char* flag, const Json& value) {
  if (value.is_boolean()) return value.get<bool>() ? flag : fmt::format("no {}", flag);
  return fmt::format("{} {}", flag, value.is_string() ? value.get<std::string>() : value.dump());
}

// The recorded options of the transcript, checked against those given on the command line.
Status UseRecordedOptions(const Json& side, const std::string& where, const std::string& path,
                          const CLI::App& command, EpisodeArgs& episode) {
  // An option the file does not name was recorded with its default.
  EpisodeArgs recorded = episode;
  IFL_TRY(recorded.FromJson(EpisodeArgs{}.ToJson(), where));
  IFL_TRY(recorded.FromJson(side, where));
  const Json given = episode.ToJson();
  const Json used = recorded.ToJson();
  for (const auto& [key, flag] : kRecordedOptions) {
    if (command.count(flag) == 0 || given[key] == used[key]) continue;
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("demo: {} cannot be honoured: the transcript {} was recorded "
                                 "with {}, and a replay must send the recorded prompts (drop the "
                                 "option, or record a new transcript with run --llm-record)",
                                 FlagText(flag, given[key]), path, FlagText(flag, used[key])));
  }
  episode = recorded;
  return {};
}

// `demo --list`: one line per shipped transcript with the outcome recorded beside it
// (data/transcripts/expected-outcomes.tsv) and, for an own goal, the goal.
int ListTranscripts() {
  for (const auto& dir : methods::DataDirectories()) {
    const std::filesystem::path root = dir + "/transcripts";
    if (!std::filesystem::exists(root / "expected-outcomes.tsv")) continue;
    auto table = ReadFile(root / "expected-outcomes.tsv");
    if (!table) return Fail(table.error().ToString());
    fmt::print("Shipped transcripts in {} (recorded from a model; outcome when recorded):\n",
               root.string());
    std::size_t start = 0;
    while (start < table->size()) {
      std::size_t end = table->find('\n', start);
      if (end == std::string::npos) end = table->size();
      const std::string line = table->substr(start, end - start);
      start = end + 1;
      if (line.empty() || line[0] == '#') continue;
      const std::size_t t1 = line.find('\t'), t2 = line.find('\t', t1 + 1);
      if (t1 == std::string::npos || t2 == std::string::npos) continue;
      const std::string name = line.substr(0, t1);
      const std::string rounds = line.substr(t2 + 1);
      std::string method = "instructflow", goal;
      if (auto side = ReadJsonFile(root / (name + ".jsonl.options.json")); side) {
        method = side->value("method", method);
        goal = side->value("goal", std::string());
      }
      fmt::print("  {:<34} {:<13} {} after {} feedback round{}{}\n", name, method,
                 line.substr(t1 + 1, t2 - t1 - 1), rounds, rounds == "1" ? "" : "s",
                 goal.empty() ? "" : fmt::format(", own goal \"{}\"", goal));
    }
    fmt::print("Replay one: instructflow demo --task T --seed N [--transcript FILE]\n");
    return 0;
  }
  return Fail(fmt::format("no shipped transcripts found in {}",
                          fmt::join(methods::DataDirectories(), ", ")));
}

int RunDemo() {
  DemoArgs& args = ParsedDemoArgs();
  if (args.list) return ListTranscripts();
  if (args.source.task.empty()) {
    const bool defaults = args.command->count("--seed") == 0 && args.transcript.empty();
    args.source.task = defaults ? kDefaultTask : "unstack";
    if (defaults) args.source.seed = kDefaultSeed;
  }
  auto entry = domains::LookupEntry(args.source.task);
  if (!entry) return Fail(entry.error().ToString());
  const std::string task_name = (*entry)->info.name;
  std::string path = args.transcript;
  if (path.empty()) {
    const std::string name = fmt::format("{}-seed{}.jsonl", task_name, args.source.seed);
    for (const auto& dir : methods::DataDirectories()) {
      const std::string candidate = dir + "/transcripts/" + name;
      if (std::filesystem::exists(candidate)) {
        path = candidate;
        break;
      }
    }
    if (path.empty()) {
      const auto shipped = Shipped();
      return Fail(fmt::format(
          "no shipped transcript for task {} seed {} (looked for transcripts/{} in {}); {}",
          task_name, args.source.seed, name, fmt::join(methods::DataDirectories(), ", "),
          shipped.empty() ? std::string("no transcripts are shipped in this build")
                          : fmt::format("shipped: {}", fmt::join(shipped, ", "))));
    }
  }
  // The recorded options and scene, so the replay sends the same prompts.
  std::optional<Json> recorded_scene;
  const bool has_options = std::filesystem::exists(path + ".options.json");
  if (has_options) {
    auto text = ReadFile(path + ".options.json");
    if (!text) return Fail(text.error().ToString());
    auto j = ParseJson(*text, path + ".options.json");
    if (!j) return Fail(j.error().ToString());
    if (auto ok = UseRecordedOptions(*j, path + ".options.json", path, *args.command, args.episode);
        !ok) {
      return Fail(ok.error().ToString());
    }
    if (j->contains("scene") && args.source.scene_file.empty()) recorded_scene = (*j)["scene"];
    // An own goal (run --goal/--predicate): the same goal, judged by the recorded judge answers.
    try {
      args.source.goal = j->value("goal", std::string());
      args.source.predicates = j->value("predicates", std::vector<std::string>());
      args.source.goal_check = j->value("goal_check", std::string("programmatic"));
      if (j->contains("seed")) args.source.seed = (*j)["seed"].get<std::uint64_t>();
    } catch (const Json::exception& e) {
      return Fail(fmt::format("{}: {}", path + ".options.json", e.what()));
    }
    args.source.judge = "replay:" + path;
  }
  const domains::InstanceOptions instance_options = args.episode.ToInstanceOptions();
  auto instance = recorded_scene ? (*entry)->load(*recorded_scene, path + ".options.json#/scene",
                                                  instance_options)
                                 : args.source.ResolveInstance(instance_options);
  if (!instance) return Fail(instance.error().ToString());
  if (recorded_scene) {
    instance = args.source.ApplyGoal(std::move(*instance));
    if (!instance) return Fail(instance.error().ToString());
  }
  fmt::print("Replaying the recorded model transcript {} with {}: {}\n", path,
             has_options ? "its recorded options" : "the options given (no options file beside it)",
             args.episode.CommandLineText());
  return RunEpisodeCommand(args.episode, **instance, args.source.seed, "replay:" + path,
                           /*no_cache=*/true);
}

}  // namespace

Command DemoCommand() {
  return {"demo",
          [](CLI::App& app) {
            CLI::App* c = app.add_subcommand(
                "demo",
                "replay a shipped model transcript through the live twin (no model); without "
                "options, an episode that fails in round 0 and is repaired (tight-row seed 1)");
            ParsedDemoArgs().command = c;
            ParsedDemoArgs().source.seed = 0;
            ParsedDemoArgs().source.AddOptions(*c);
            ParsedDemoArgs().episode.out_dir = "runs/demo";
            ParsedDemoArgs().episode.AddOptions(*c);
            c->add_option("--transcript", ParsedDemoArgs().transcript,
                          "replay this transcript instead of the shipped one");
            c->add_flag("--list", ParsedDemoArgs().list,
                        "list the shipped transcripts and their recorded outcomes");
          },
          RunDemo};
}

}  // namespace ifl::cli
