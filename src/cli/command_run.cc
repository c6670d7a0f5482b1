// `instructflow run`: one episode of a method on a task scene with a model.
//   instructflow run --task unstack --seed 0 --llm openai:gpt-4o [--out runs/]
//   instructflow run --task unstack --seed 0 --llm exchange:DIR --llm-record FILE
// --llm-record FILE records every answer (record:FILE=SPEC) and writes FILE.options.json with
// the method options and the scene, so `demo` can replay the transcript with the same prompts.
#include <fmt/core.h>

#include "cli/commands.h"
#include "cli/episode_runner.h"
#include "cli/scene_source.h"
#include "llm/provider_factory.h"

namespace ifl::cli {

namespace {

struct RunArgs {
  SceneSource source;
  EpisodeArgs episode;
  std::string llm;
  std::string record;
  bool no_cache = false;
};

RunArgs& Args() {
  static RunArgs args;
  return args;
}

int Run() {
  RunArgs& args = Args();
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
  if (!args.record.empty()) {
    provider_spec = fmt::format("record:{}={}", args.record, *spec);
    Json side = args.episode.ToJson();
    side["task"] = args.source.task;
    if (!args.source.goal.empty()) side["goal"] = args.source.goal;
    if (!args.source.predicates.empty()) side["predicates"] = args.source.predicates;
    side["seed"] = args.source.seed;
    side["llm"] = *spec;
    // The scene itself, so a replay does not depend on the scene generator staying the same.
    side["scene"] = Json::parse((*instance)->SceneJson().dump());
    side["note"] = "options of the run that recorded the transcript beside this file";
    if (auto ok = WriteFileAtomic(args.record + ".options.json", side.dump(2) + "\n"); !ok) {
      return Fail(ok.error().ToString());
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
            Args().source.AddOptions(*c);
            Args().source.AddGoalOptions(*c);
            Args().episode.AddOptions(*c);
            c->add_option("--llm", Args().llm,
                          "provider spec: openai:MODEL[@URL], replay:FILE, record:FILE=SPEC, "
                          "exchange:DIR, command:CMD (default $INSTRUCTFLOW_LLM)");
            c->add_option("--llm-record", Args().record,
                          "append every model answer to this transcript (JSON lines)");
            c->add_flag("--no-cache", Args().no_cache, "do not use the response cache");
          },
          Run};
}

}  // namespace ifl::cli
