// `instructflow scene`: prints a task's scene as the state text a model sees (the blocks
// belief text, or the drawing TurtleState text), or as JSON.
//   instructflow scene --task unstack --seed 3 [--json]
//   instructflow scene --task ycb-stacking --seed 1 --ycb-dir DIR   (real YCB meshes)
//   instructflow scene --task star --seed 1 [--json]
//   instructflow scene [--task star] --scene scene.json
// Without --task a scene file is a blocks scene unless its JSON says "domain": "drawing".
#include <fmt/core.h>

#include "cli/commands.h"
#include "cli/scene_source.h"
#include "core/json.h"
#include "domains/blocks/belief_text.h"
#include "domains/drawing/turtle_state.h"
#include "domains/scene_json.h"

namespace ifl::cli {

namespace {

struct SceneArgs {
  SceneSource source;
  bool json = false;
  std::string ycb_dir;  // YCB: the objects' geometry (resting heights) from the real meshes
};

SceneArgs& ParsedSceneArgs() {
  static SceneArgs args;
  return args;
}

// A scene file given without --task: drawing when it says so, else blocks.
int PrintSceneFile(const std::string& path, bool json) {
  auto text = ReadFile(path);
  if (!text) return Fail(text.error().ToString());
  auto parsed = ParseJson(*text, path);
  if (parsed && parsed->is_object() && parsed->value("domain", std::string()) == "drawing") {
    auto state = drawing::TurtleStateFromJson(*parsed, path);
    if (!state) return Fail(state.error().ToString());
    fmt::print("{}\n", json ? drawing::ToJson(*state).dump(2) : state->ToString());
    return 0;
  }
  auto scene = domains::LoadSceneFile(path);
  if (!scene) return Fail(scene.error().ToString());
  if (json) {
    fmt::print("{}\n", domains::SceneToJson(*scene).dump(2));
  } else {
    fmt::print("{}\n", blocks::BeliefText(*scene));
  }
  return 0;
}

int RunScene() {
  const SceneArgs& args = ParsedSceneArgs();
  if (args.source.task.empty()) {
    if (args.source.scene_file.empty()) {
      // The error names the choices.
      auto scene = args.source.Resolve(nullptr);
      return Fail(scene.error().ToString());
    }
    return PrintSceneFile(args.source.scene_file, args.json);
  }
  auto instance = args.source.ResolveInstance({.ycb_mesh_dir = args.ycb_dir});
  if (!instance) return Fail(instance.error().ToString());
  if (args.json) {
    fmt::print("{}\n", (*instance)->SceneJson().dump(2));
  } else {
    fmt::print("{}\n", (*instance)->StateText());
  }
  return 0;
}

}  // namespace

Command SceneCommand() {
  return {"scene",
          [](CLI::App& app) {
            CLI::App* c = app.add_subcommand(
                "scene",
                "print a task's scene (the model's state text by default, --json for "
                "JSON)");
            ParsedSceneArgs().source.AddOptions(*c);
            c->add_flag("--json", ParsedSceneArgs().json, "print the scene as JSON");
            c->add_option("--ycb-dir", ParsedSceneArgs().ycb_dir,
                          "YCB: the objects' geometry from the real meshes under this dataset "
                          "folder (<id>_<name>/google_16k/nontextured.ply)");
          },
          RunScene};
}

}  // namespace ifl::cli
