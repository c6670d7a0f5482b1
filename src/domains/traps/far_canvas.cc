#include "domains/traps/far_canvas.h"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "domains/drawing/canvas.h"
#include "domains/drawing/obstacle.h"
#include "domains/drawing/star_check.h"
#include "domains/drawing/stroke_graph.h"

namespace ifl::traps {

namespace {

constexpr int kObstacles = 3;
constexpr int kMaxAttempts = 10000;

}  // namespace

Result<drawing::TurtleState> GenerateFarCanvasScene(Rng& rng) {
  drawing::TurtleState state;
  for (int attempt = 0;
       attempt < kMaxAttempts && static_cast<int>(state.obstacles.size()) < kObstacles; ++attempt) {
    drawing::Obstacle o;
    o.x_pos = rng.Uniform(10.0, 90.0);
    o.y_pos = rng.Uniform(8.0, 22.0);
    o.radius = rng.Uniform(4.0, 8.0);
    o.color =
        std::string(drawing::kObstacleColors[rng.UniformInt(drawing::kObstacleColors.size())].name);
    bool ok = o.y_pos - o.radius > drawing::kCanvasMin;
    for (const drawing::Obstacle& other : state.obstacles) {
      if (std::hypot(o.x_pos - other.x_pos, o.y_pos - other.y_pos) <= o.radius + other.radius)
        ok = false;
    }
    if (!ok) continue;
    o.name = fmt::format("obstacle_{}", state.obstacles.size());
    state.obstacles.push_back(std::move(o));
  }
  if (static_cast<int>(state.obstacles.size()) < kObstacles) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("far-canvas: could not place {} disjoint obstacles in {} attempts",
                                 kObstacles, kMaxAttempts));
  }
  return state;
}

drawing::GoalCheck CheckFarCanvas(const drawing::TurtleState& state) {
  const std::vector<drawing::Segment> lines = state.Segments();
  drawing::GoalCheck star = drawing::CheckStar(lines);
  if (!star.passed) return star;
  // CheckStar passed: the graph has exactly 5 junctions, the star's points
  const drawing::StrokeGraph graph(lines, drawing::kDefaultJoinTolerance);
  drawing::Point center{};
  for (int j = 0; j < graph.num_junctions(); ++j) center = center + graph.Position(j);
  center = (1.0 / graph.num_junctions()) * center;
  double mean = 0.0;
  for (int j = 0; j < graph.num_junctions(); ++j) {
    mean += drawing::Norm(graph.Position(j) - center) / graph.num_junctions();
  }
  if (std::abs(mean - kFarCanvasRadius) > kFarCanvasRadiusTolerance) {
    return drawing::GoalCheck::Fail(fmt::format(
        "the star's points are {:.1f} from their centre ({:.1f}, {:.1f}) on average; the goal "
        "asks for {:.1f} to {:.1f}",
        mean, center.x, center.y, kFarCanvasRadius - kFarCanvasRadiusTolerance,
        kFarCanvasRadius + kFarCanvasRadiusTolerance));
  }
  for (const drawing::Segment& s : lines) {
    for (const drawing::Point& p : {s.a, s.b}) {
      if (!drawing::InsideCanvas(p)) {
        return drawing::GoalCheck::Fail(
            fmt::format("a line ends at ({:.1f}, {:.1f}), outside the canvas [0, 100]²", p.x, p.y));
      }
    }
  }
  return drawing::GoalCheck::Pass(
      fmt::format("{}; inside the canvas, radius {:.1f} as asked", star.reason, mean));
}

drawing::DrawingTaskSpec FarCanvasSpec() {
  domains::Budget budget{.protocol_samples = drawing::kDrawingSampleBudget,
                         .paper_samples = drawing::kDrawingSampleBudget,
                         .max_env_steps = drawing::kDrawingMaxEnvSteps};
  drawing::DrawingTaskSpec spec;
  spec.info = domains::TaskInfo{
      "far-canvas",
      "drawing",
      {"traps"},
      fmt::format("Draw a pentagram star of radius {:.0f} (its five points {} to {} canvas units "
                  "from their centre) anywhere on the canvas, every line fully inside it",
                  kFarCanvasRadius, kFarCanvasRadius - kFarCanvasRadiusTolerance,
                  kFarCanvasRadius + kFarCanvasRadiusTolerance),
      budget};
  spec.check = CheckFarCanvas;
  spec.embodied_options.origin_y = kFarCanvasOriginY;
  return spec;
}

}  // namespace ifl::traps
