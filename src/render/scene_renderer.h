// Offscreen pictures of a tabletop scene from the twin's own MuJoCo model: MuJoCo's renderer
// on an OSMesa context (software GL, no display needed; Debian libosmesa6-dev), from fixed
// cameras. The robot's collision boxes are not drawn; markers (small spheres) can show where
// an action aims. The same scene, state, view and size give the same pixels.
//
// A SceneRenderer owns one GL context and is used from one thread at a time.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "core/error.h"
#include "core/pose.h"
#include "render/image.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace ifl::render {

// front: from in front of the table, above it, looking at the workspace and the robot (the
// paper's figures); top: straight down, x to the right and the robot's side (+y) at the top.
enum class View { kFront, kTop };
inline constexpr View kViews[] = {View::kFront, View::kTop};
std::string_view ViewName(View view);
Result<View> ParseView(std::string_view name);

// The table as drawn (the twin's own plane is dark grey; pictures use a light wood colour).
inline constexpr std::array<float, 4> kTableRgba = {0.82f, 0.74f, 0.60f, 1.0f};

struct Marker {
  Vec3 position = Vec3::Zero();
  std::array<float, 4> rgba = {0.1f, 0.8f, 0.2f, 0.8f};
  double radius = 0.01;  // m
};

struct RenderOptions {
  int width = 640;
  int height = 480;
};

// Every object of `scene` at its scene pose, nothing held.
sim::WorldState InitialState(const sim::Scene& scene);

class SceneRenderer {
 public:
  // Builds the twin's model of `scene` and a GL context of the requested size.
  static Result<std::unique_ptr<SceneRenderer>> Create(const sim::Scene& scene,
                                                       const RenderOptions& options = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // The scene with its movable objects at `state`'s poses (objects the state does not name
  // stay at their scene poses). An object name the scene does not have is an error.
  Result<Image> Render(const sim::WorldState& state, View view,
                       std::span<const Marker> markers = {});
  // Where a world point appears in the images of `view`: (column, row) in pixels from the
  // top-left corner; nullopt behind the camera.
  std::optional<std::array<double, 2>> Project(const Vec3& point, View view) const;

  int width() const;
  int height() const;

 private:
  struct State;
  explicit SceneRenderer(std::unique_ptr<State> state);
  std::unique_ptr<State> s_;
};

}  // namespace ifl::render
