// `instructflow scene`: prints a task's scene as the planner's belief text, or as JSON.
//   instructflow scene --task unstack --seed 3 [--json]
//   instructflow scene --scene scene.json
#include <fmt/core.h>

#include "cli/commands.h"
#include "cli/scene_source.h"
#include "domains/blocks/belief_text.h"
#include "domains/scene_json.h"

namespace ifl::cli {

namespace {

struct SceneArgs {
  SceneSource source;
  bool json = false;
};

SceneArgs& Args() {
  static SceneArgs args;
  return args;
}

}  // namespace

Command SceneCommand() {
  return {"scene",
          [](CLI::App& app) {
            CLI::App* c = app.add_subcommand(
                "scene", "print a task's scene (belief text by default, --json for JSON)");
            Args().source.AddOptions(*c);
            c->add_flag("--json", Args().json, "print the scene as JSON");
          },
          [] {
            auto task = Args().source.ResolveTask(/*require_task=*/false);
            if (!task) return Fail(task.error().ToString());
            auto scene = Args().source.Resolve(*task);
            if (!scene) return Fail(scene.error().ToString());
            if (Args().json) {
              fmt::print("{}\n", domains::SceneToJson(*scene).dump(2));
            } else {
              fmt::print("{}\n", blocks::BeliefText(*scene));
            }
            return 0;
          }};
}

}  // namespace ifl::cli
