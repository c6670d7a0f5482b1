// `instructflow demo`: replays a shipped model transcript (data/transcripts/<task>-seed<N>
// .jsonl, recorded from a model with `run --llm-record`) through the live twin and prints the
// same trace as `run`. Needs no model and no network. The options file beside the transcript
// (written by `run --llm-record`) supplies the method options and the recorded scene.
//   instructflow demo [--task unstack --seed 0]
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
  SceneSource source;
  EpisodeArgs episode;
  std::string transcript;
};

DemoArgs& Args() {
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

int Run() {
  DemoArgs& args = Args();
  if (args.source.task.empty()) args.source.task = "unstack";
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
  if (std::filesystem::exists(path + ".options.json")) {
    auto text = ReadFile(path + ".options.json");
    if (!text) return Fail(text.error().ToString());
    auto j = ParseJson(*text, path + ".options.json");
    if (!j) return Fail(j.error().ToString());
    if (auto ok = args.episode.FromJson(*j, path + ".options.json"); !ok) {
      return Fail(ok.error().ToString());
    }
    if (j->contains("scene") && args.source.scene_file.empty()) recorded_scene = (*j)["scene"];
  }
  const domains::InstanceOptions instance_options = args.episode.ToInstanceOptions();
  auto instance = recorded_scene ? (*entry)->load(*recorded_scene, path + ".options.json#/scene",
                                                  instance_options)
                                 : args.source.ResolveInstance(instance_options);
  if (!instance) return Fail(instance.error().ToString());
  fmt::print("Replaying the recorded model transcript {}\n", path);
  return RunEpisodeCommand(args.episode, **instance, args.source.seed, "replay:" + path,
                           /*no_cache=*/true);
}

}  // namespace

Command DemoCommand() {
  return {"demo",
          [](CLI::App& app) {
            CLI::App* c = app.add_subcommand(
                "demo", "replay a shipped model transcript through the live twin (no model)");
            Args().source.seed = 0;
            Args().source.AddOptions(*c);
            Args().episode.out_dir = "runs/demo";
            Args().episode.AddOptions(*c);
            c->add_option("--transcript", Args().transcript,
                          "replay this transcript instead of the shipped one");
          },
          Run};
}

}  // namespace ifl::cli
