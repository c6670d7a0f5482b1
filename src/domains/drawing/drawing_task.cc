#include "domains/drawing/drawing_task.h"

#include <fmt/format.h>

#include "core/check.h"
#include "domains/drawing/arrow_check.h"
#include "domains/drawing/drawing_twin.h"
#include "domains/drawing/embodied_drawing_twin.h"
#include "domains/drawing/enclosed_check.h"
#include "domains/drawing/letter_check.h"
#include "domains/drawing/scene_generator.h"
#include "domains/drawing/star_check.h"

namespace ifl::drawing {

const DrawingTaskInfo& Info(DrawingGoal goal) {
  for (const DrawingTaskInfo& info : kDrawingTasks) {
    if (info.goal == goal) return info;
  }
  IFL_CHECK(false, "unknown drawing goal {}", static_cast<int>(goal));
  return kDrawingTasks[0];
}

std::optional<DrawingGoal> DrawingGoalFromName(std::string_view name) {
  for (const DrawingTaskInfo& info : kDrawingTasks) {
    if (info.name == name) return info.goal;
  }
  return std::nullopt;
}

GoalCheck CheckGoal(DrawingGoal goal, const TurtleState& state) {
  const std::vector<Segment> lines = state.Segments();
  switch (goal) {
    case DrawingGoal::kStar:
      return CheckStar(lines);
    case DrawingGoal::kArrow:
      return CheckArrow(lines, state.obstacles);
    case DrawingGoal::kLetters:
      return CheckLetterM(lines);
    case DrawingGoal::kEnclosed:
      return CheckEnclosed(lines, state.obstacles);
  }
  IFL_CHECK(false, "unknown drawing goal {}", static_cast<int>(goal));
  return {};
}

Result<TurtleState> DrawingSceneForSeed(std::uint64_t seed) {
  Rng rng(seed);
  return GenerateScene(rng);
}

std::unique_ptr<sim::PlanSimulator> MakeDrawingTwin(const TurtleState& scene, bool embodied) {
  if (embodied) return std::make_unique<EmbodiedDrawingTwin>(scene);
  return std::make_unique<DrawingTwin>(scene);
}

Status ValidateDrawingPlan(const Plan& plan, std::string_view where) {
  for (std::size_t i = 0; i < plan.size(); ++i) {
    auto line = ParseDrawLine(plan[i]);
    if (!line) {
      return MakeError(ErrorCode::kInvalidArgument, line.error().message,
                       fmt::format("{}[{}]", where, i));
    }
  }
  return {};
}

}  // namespace ifl::drawing
