#include "domains/drawing/scene_generator.h"

#include <fmt/format.h>

#include "domains/drawing/canvas.h"

namespace ifl::drawing {

namespace {

bool StrictlyInside(const Obstacle& o) {
  return o.x_pos - o.radius > kCanvasMin && o.x_pos + o.radius < kCanvasMax &&
         o.y_pos - o.radius > kCanvasMin && o.y_pos + o.radius < kCanvasMax;
}

bool Disjoint(const Obstacle& a, const Obstacle& b) {
  const Point d = a.center() - b.center();
  const double reach = a.radius + b.radius;
  return Dot(d, d) > reach * reach;
}

}  // namespace

Result<TurtleState> GenerateScene(Rng& rng, const SceneOptions& options) {
  if (options.num_obstacles < 0 || !(options.min_radius > 0.0) ||
      !(options.max_radius >= options.min_radius) || options.max_attempts < 0) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("bad scene options: {} obstacles, radius [{}, {}], {} attempts",
                                 options.num_obstacles, options.min_radius, options.max_radius,
                                 options.max_attempts));
  }
  TurtleState state;
  int attempts = 0;
  while (static_cast<int>(state.obstacles.size()) < options.num_obstacles) {
    if (attempts++ >= options.max_attempts) {
      return MakeError(
          ErrorCode::kInvalidArgument,
          fmt::format("placed only {} of {} obstacles in {} attempts", state.obstacles.size(),
                      options.num_obstacles, options.max_attempts));
    }
    Obstacle candidate;
    candidate.x_pos = rng.Uniform(kCanvasMin, kCanvasMax);
    candidate.y_pos = rng.Uniform(kCanvasMin, kCanvasMax);
    candidate.radius = rng.Uniform(options.min_radius, options.max_radius);
    candidate.color = std::string(kObstacleColors[rng.UniformInt(kObstacleColors.size())].name);
    if (!StrictlyInside(candidate)) continue;
    bool free = true;
    for (const Obstacle& o : state.obstacles) free = free && Disjoint(candidate, o);
    if (!free) continue;
    candidate.name = fmt::format("obstacle_{}", state.obstacles.size());
    state.obstacles.push_back(std::move(candidate));
  }
  return state;
}

bool IsValidLayout(const TurtleState& state) {
  for (std::size_t i = 0; i < state.obstacles.size(); ++i) {
    if (!StrictlyInside(state.obstacles[i])) return false;
    for (std::size_t j = i + 1; j < state.obstacles.size(); ++j) {
      if (!Disjoint(state.obstacles[i], state.obstacles[j])) return false;
    }
  }
  return true;
}

}  // namespace ifl::drawing
