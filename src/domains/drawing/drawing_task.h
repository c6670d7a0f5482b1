// The four drawing tasks of the paper (protocol §4.4): their goal text, and the goal check
// that judges a final TurtleState (PRoC3S has none; DrawShape's reward is always 0).
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "domains/drawing/goal_check.h"
#include "domains/drawing/turtle_state.h"

namespace ifl::drawing {

enum class DrawingGoal { kStar, kArrow, kLetters, kEnclosed };

struct DrawingTaskInfo {
  DrawingGoal goal;
  std::string_view name;       // "star", "arrow", "letters", "enclosed"
  std::string_view goal_text;  // the protocol's goal string, verbatim
};

inline constexpr std::array<DrawingTaskInfo, 4> kDrawingTasks = {{
    {DrawingGoal::kStar, "star", "draw a pentagram star"},
    {DrawingGoal::kArrow, "arrow", "draw an arrow pointing to the largest object"},
    {DrawingGoal::kLetters, "letters", "draw the letter M"},
    {DrawingGoal::kEnclosed, "enclosed", "draw a rectangle that encloses any obstacle"},
}};

const DrawingTaskInfo& Info(DrawingGoal goal);
std::optional<DrawingGoal> DrawingGoalFromName(std::string_view name);

// Judges the lines drawn in `state` (all of them, including ones drawn before the plan) with
// the default tolerances of each check.
GoalCheck CheckGoal(DrawingGoal goal, const TurtleState& state);

}  // namespace ifl::drawing
