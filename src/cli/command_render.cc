// `instructflow render`: pictures of a tabletop scene from the twin (MuJoCo's renderer on
// OSMesa, no display needed), as PNG files in --out: the scene (scene-<view>.png), with --plan
// one frame per action (plan-<k>-<action>-<view>.png: the state after the action, its target
// marked green, red when the step violated something), and with --state RECORD the executed
// final state of the episode record's last executed round (final-<view>.png).
//   instructflow render --task pyramid --seed 1 --out pictures/
//   instructflow render --task pyramid --seed 1 --plan tests/data/plans/pyramid_seed1.json --out p/
//   instructflow render --state runs/instructflow-unstack-seed0.json --out p/  # the record's scene
//   instructflow render --scene scene.json --view top --out p/
// A drawing task draws its canvas instead (cairo), as SVG and PNG: canvas-scene.{svg,png}, with
// --plan the strokes the plan draws in the task's twin (canvas-plan.*), with --state RECORD the
// record's last executed canvas (canvas-final.*); --width sets the square's size.
//   instructflow render --task star --seed 1 --plan tests/data/plans/star_seed1.json --out p/
// Same input, same pixels. Exit code 0, or 2 on bad input.
#include <fmt/core.h>

#include <filesystem>

#include "cli/commands.h"
#include "cli/episode_report.h"
#include "cli/scene_source.h"
#include "core/json.h"
#include "domains/scene_json.h"
#include "render/scene_renderer.h"
#include "render/world_state_json.h"

namespace ifl::cli {

namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  SceneSource source;
  std::string plan_file;
  std::string record_file;
  std::string out_dir;
  std::string view = "both";
  int width = 640;
  int height = 480;
};

RenderArgs& ParsedRenderArgs() {
  static RenderArgs args;
  return args;
}

// Where an action aims: the point of pick/place [x, y, z], or the position of a place pose.
std::optional<Vec3> Target(const Action& a) {
  if (a.params.size() == 3 && std::holds_alternative<double>(a.params[0]) &&
      std::holds_alternative<double>(a.params[1]) && std::holds_alternative<double>(a.params[2])) {
    return Vec3(std::get<double>(a.params[0]), std::get<double>(a.params[1]),
                std::get<double>(a.params[2]));
  }
  for (auto it = a.params.rbegin(); it != a.params.rend(); ++it) {
    if (const Pose* p = std::get_if<Pose>(&*it); p != nullptr && a.name == "place") {
      return p->position;
    }
  }
  return std::nullopt;
}

// The final state of the record's last round that executed a plan.
Result<sim::WorldState> RecordFinalState(const Json& record, const std::string& path) {
  if (record.contains("rounds") && record["rounds"].is_array()) {
    const Json& rounds = record["rounds"];
    for (std::size_t i = rounds.size(); i-- > 0;) {
      const Json* exec = nullptr;
      if (rounds[i].contains("check") && rounds[i]["check"].is_object() &&
          rounds[i]["check"].contains("execution") && rounds[i]["check"]["execution"].is_object()) {
        exec = &rounds[i]["check"]["execution"];
      }
      if (exec == nullptr || !exec->contains("final_state")) continue;
      return render::WorldStateFromJson(
          (*exec)["final_state"],
          fmt::format("{}#/rounds/{}/check/execution/final_state", path, i));
    }
  }
  return MakeError(ErrorCode::kInvalidArgument,
                   "the record has no executed final state (no round executed a plan)", path);
}

Result<sim::Scene> TabletopScene(const domains::TaskInstance& instance) {
  if (instance.ObservedTabletopScene() == nullptr) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("task {} is a {} task: render draws tabletop scenes (blocks, YCB)",
                                 instance.info().name, instance.info().domain));
  }
  return domains::SceneFromJson(Json::parse(instance.SceneJson().dump()), "the task's scene");
}

// The last executed canvas of a drawing record.
Result<Json> RecordFinalCanvas(const Json& record, const std::string& path) {
  if (record.contains("rounds") && record["rounds"].is_array()) {
    const Json& rounds = record["rounds"];
    for (std::size_t i = rounds.size(); i-- > 0;) {
      const Json& r = rounds[i];
      if (r.contains("check") && r["check"].is_object() && r["check"].contains("execution") &&
          r["check"]["execution"].is_object() && r["check"]["execution"].contains("final_state")) {
        return r["check"]["execution"]["final_state"];
      }
    }
  }
  return MakeError(ErrorCode::kInvalidArgument,
                   "the record has no executed final state (no round executed a plan)", path);
}

// A drawing task's canvas as SVG and PNG (render/canvas.h).
int RenderCanvas(const RenderArgs& args, const domains::TaskInstance* instance,
                 const std::optional<Json>& record) {
  std::error_code ec;
  fs::create_directories(args.out_dir, ec);
  if (ec) return Fail(fmt::format("{}: cannot create the folder: {}", args.out_dir, ec.message()));
  const render::CanvasOptions options{.size = args.width};
  int written = 0;
  auto write = [&](const Json& turtle_state, const std::string& where,
                   const std::string& stem) -> Status {
    IFL_ASSIGN_OR_RETURN(render::Canvas canvas, CanvasFromJson(turtle_state, where));
    IFL_ASSIGN_OR_RETURN(std::string svg, render::CanvasSvg(canvas, options));
    IFL_ASSIGN_OR_RETURN(render::Image image, render::CanvasImage(canvas, options));
    const fs::path svg_path = fs::path(args.out_dir) / (stem + ".svg");
    const fs::path png_path = fs::path(args.out_dir) / (stem + ".png");
    IFL_TRY(WriteFileAtomic(svg_path, svg));
    IFL_TRY(render::WritePng(image, png_path));
    fmt::print("{}\n{}\n", svg_path.string(), png_path.string());
    written += 2;
    return {};
  };
  const Json scene =
      instance != nullptr ? Json::parse(instance->SceneJson().dump()) : (*record)["scene"];
  if (auto ok = write(scene, "the scene", "canvas-scene"); !ok) return Fail(ok.error().ToString());
  if (!args.plan_file.empty()) {
    if (instance == nullptr) return Fail("--plan needs --task NAME: its twin draws the plan");
    auto j = ReadJsonFile(args.plan_file);
    if (!j) return Fail(j.error().ToString());
    auto plan = PlanFromJson(*j, args.plan_file);
    if (!plan) return Fail(plan.error().ToString());
    if (auto ok = instance->ValidatePlan(*plan, args.plan_file); !ok) {
      return Fail(ok.error().ToString());
    }
    auto out = instance->Execute(*plan, {.place_noise_stddev = 0.0, .seed = instance->seed()});
    if (!out) return Fail(out.error().ToString());
    for (std::size_t i = 0; i < out->step_violations.size(); ++i) {
      for (const Violation& v : out->step_violations[i]) {
        fmt::print("Step {}, Action {}, Violation: {}\n", i, (*plan)[i].name, v.message);
      }
    }
    if (auto ok = write(out->final_state, args.plan_file, "canvas-plan"); !ok) {
      return Fail(ok.error().ToString());
    }
  }
  if (record) {
    auto canvas = RecordFinalCanvas(*record, args.record_file);
    if (!canvas) return Fail(canvas.error().ToString());
    if (auto ok = write(*canvas, args.record_file, "canvas-final"); !ok) {
      return Fail(ok.error().ToString());
    }
  }
  fmt::print("Drew {} file{} ({}x{} canvas) into {}\n", written, written == 1 ? "" : "s",
             args.width, args.width, args.out_dir);
  return 0;
}

int RunRender() {
  const RenderArgs& args = ParsedRenderArgs();
  std::vector<render::View> views;
  if (args.view == "both") {
    views.assign(std::begin(render::kViews), std::end(render::kViews));
  } else {
    auto v = render::ParseView(args.view);
    if (!v) return Fail(v.error().ToString() + " or both");
    views.push_back(*v);
  }
  std::optional<Json> record;
  std::optional<sim::WorldState> final_state;
  if (!args.record_file.empty()) {
    auto j = ReadJsonFile(args.record_file);
    if (!j) return Fail(j.error().ToString());
    record = std::move(*j);
  }
  std::unique_ptr<domains::TaskInstance> instance;
  if (!args.source.task.empty() || !args.source.task_file.empty()) {
    auto made = args.source.ResolveInstance();
    if (!made) return Fail(made.error().ToString());
    instance = std::move(*made);
  }
  const bool drawing = instance ? instance->info().domain == "drawing"
                                : record && record->is_object() &&
                                      record->value("domain", "") == "drawing" &&
                                      record->contains("scene");
  if (drawing) return RenderCanvas(args, instance.get(), record);
  if (record) {
    auto state = RecordFinalState(*record, args.record_file);
    if (!state) return Fail(state.error().ToString());
    final_state = std::move(*state);
  }
  Result<sim::Scene> scene = MakeError(ErrorCode::kInvalidArgument, "");
  if (instance) {
    scene = TabletopScene(*instance);
  } else if (!args.source.scene_file.empty()) {
    scene = domains::LoadSceneFile(args.source.scene_file);
  } else if (record && record->contains("scene")) {
    scene = domains::SceneFromJson((*record)["scene"], args.record_file + "#/scene");
  } else {
    return Fail("give --task NAME [--seed N], --task-file FILE, --scene FILE or --state RECORD");
  }
  if (!scene) return Fail(scene.error().ToString());
  if (!args.plan_file.empty() && !instance) {
    return Fail("--plan needs --task NAME (or --task-file FILE): its twin steps the plan");
  }

  auto renderer =
      render::SceneRenderer::Create(*scene, {.width = args.width, .height = args.height});
  if (!renderer) return Fail(renderer.error().ToString());
  std::error_code ec;
  fs::create_directories(args.out_dir, ec);
  if (ec) return Fail(fmt::format("{}: cannot create the folder: {}", args.out_dir, ec.message()));
  int written = 0;
  const auto write = [&](const sim::WorldState& state, const std::string& stem,
                         std::span<const render::Marker> markers) -> Status {
    for (render::View view : views) {
      IFL_ASSIGN_OR_RETURN(render::Image image, (*renderer)->Render(state, view, markers));
      const fs::path path =
          fs::path(args.out_dir) / fmt::format("{}-{}.png", stem, render::ViewName(view));
      IFL_TRY(render::WritePng(image, path));
      fmt::print("{}\n", path.string());
      ++written;
    }
    return {};
  };
  if (auto ok = write(render::InitialState(*scene), "scene", {}); !ok) {
    return Fail(ok.error().ToString());
  }

  if (!args.plan_file.empty()) {
    auto text = ReadFile(args.plan_file);
    if (!text) return Fail(text.error().ToString());
    auto j = ParseJson(*text, args.plan_file);
    if (!j) return Fail(j.error().ToString());
    auto plan = PlanFromJson(*j, args.plan_file);
    if (!plan) return Fail(plan.error().ToString());
    if (auto ok = instance->ValidatePlan(*plan, args.plan_file); !ok) {
      return Fail(ok.error().ToString());
    }
    std::unique_ptr<sim::PlanSimulator> simulator = instance->MakeSimulator();
    auto* twin = dynamic_cast<sim::Twin*>(simulator.get());
    if (twin == nullptr) return Fail("the task's simulator is not the tabletop twin");
    for (std::size_t i = 0; i < plan->size(); ++i) {
      const Action& a = (*plan)[i];
      const std::vector<Violation> violations = twin->Step(a, int(i));
      for (const Violation& v : violations) {
        fmt::print("Step {}, Action {}, Violation: {}\n", i, a.name, v.message);
      }
      std::vector<render::Marker> markers;
      if (auto target = Target(a)) {
        render::Marker m{.position = *target};
        if (!violations.empty()) m.rgba = {0.9f, 0.1f, 0.1f, 0.85f};
        markers.push_back(m);
      }
      if (auto ok = write(twin->State(), fmt::format("plan-{:02}-{}", i + 1, a.name), markers);
          !ok) {
        return Fail(ok.error().ToString());
      }
    }
  }
  if (final_state) {
    if (auto ok = write(*final_state, "final", {}); !ok) return Fail(ok.error().ToString());
  }
  fmt::print("Rendered {} image{} ({}x{}) into {}\n", written, written == 1 ? "" : "s", args.width,
             args.height, args.out_dir);
  return 0;
}

}  // namespace

Command RenderCommand() {
  return {"render",
          [](CLI::App& app) {
            CLI::App* c = app.add_subcommand(
                "render",
                "PNG pictures of a tabletop scene from the twin: the scene, a plan one frame per "
                "action, an episode record's executed final state");
            RenderArgs& args = ParsedRenderArgs();
            args.source.AddOptions(*c);
            c->add_option("--task-file", args.source.task_file,
                          "an own task in TOML (docs/own-tasks.md)");
            c->add_option("--plan", args.plan_file,
                          "JSON list of actions: one frame per action, after it");
            c->add_option("--state", args.record_file,
                          "episode record (JSON): its scene, and the executed final state of "
                          "its last executed round");
            c->add_option("--out", args.out_dir, "folder for the PNG files")->required();
            c->add_option("--view", args.view, "front, top or both")->capture_default_str();
            c->add_option("--width", args.width, "image width in pixels")->capture_default_str();
            c->add_option("--height", args.height, "image height in pixels")->capture_default_str();
          },
          RunRender};
}

}  // namespace ifl::cli
