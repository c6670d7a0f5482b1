#include "domains/drawing/drawing_task.h"

#include "core/check.h"
#include "domains/drawing/arrow_check.h"
#include "domains/drawing/enclosed_check.h"
#include "domains/drawing/letter_check.h"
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

}  // namespace ifl::drawing
