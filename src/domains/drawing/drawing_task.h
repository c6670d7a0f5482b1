// The four drawing tasks of the paper (protocol §4.4): their goal text, and the goal check
// that judges a final TurtleState (PRoC3S has none; DrawShape's reward is always 0).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

#include "core/action.h"
#include "core/error.h"
#include "domains/drawing/goal_check.h"
#include "domains/drawing/turtle_state.h"
#include "sim/simulator.h"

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

// CCSP sample budget and executed-action cap of the drawing configs (protocol appendix B).
inline constexpr int kDrawingSampleBudget = 10000;
inline constexpr int kDrawingMaxEnvSteps = 50;

const DrawingTaskInfo& Info(DrawingGoal goal);
std::optional<DrawingGoal> DrawingGoalFromName(std::string_view name);

// Judges the lines drawn in `state` (all of them, including ones drawn before the plan) with
// the default tolerances of each check.
GoalCheck CheckGoal(DrawingGoal goal, const TurtleState& state);

// The episode's scene: GenerateScene(Rng(seed)) with the protocol's options. It does not
// depend on the goal, so the four tasks share a layout per seed.
Result<TurtleState> DrawingSceneForSeed(std::uint64_t seed);

// The twin a plan is checked in: the planar twin, or the embodied one (the paper's runs).
std::unique_ptr<sim::PlanSimulator> MakeDrawingTwin(const TurtleState& scene, bool embodied);

// Every action is draw_line with 4 finite numbers; otherwise an error located at
// "<where>[i]" with the twin's message.
Status ValidateDrawingPlan(const Plan& plan, std::string_view where);

}  // namespace ifl::drawing
