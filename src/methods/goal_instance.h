// An own goal on a task instance: the goal text replaces the catalog sentence everywhere the
// agents see it (TaskInfo::goal), and execution is judged in the order (docs/own-tasks.md):
//   1. the catalog task's programmatic check, when the goal is the catalog's own;
//   2. the goal predicates (constraints/evaluator.h), evaluated exactly on the final state;
//   3. the judge model (agents/goal_judge.h) on the goal and the initial and final state text;
//   4. otherwise no verdict ("none": the final state is in the record, nothing is claimed).
// The GoalResult says which one decided (judged_by) and keeps its output (details).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "constraints/evaluator.h"
#include "constraints/world_view.h"
#include "domains/task_instance.h"
#include "llm/provider.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace ifl::methods {

// Who decides a goal (--goal-check): the programmatic check (the catalog task's check, the
// goal predicates or the text judge, in the order above), the VLM judge on renders of the
// scene before and after (agents::JudgeGoalFromPictures), or both: the programmatic verdict
// decides and the VLM's is kept beside it (details.verdicts) for the agreement report.
enum class GoalCheck { kProgrammatic, kVlm, kBoth };
std::string_view GoalCheckName(GoalCheck check);
Result<GoalCheck> ParseGoalCheck(std::string_view text);

struct GoalOptions {
  std::string goal;  // empty: keep the catalog goal (and its check)
  // The instance's name in records and the results-store key; empty: "<task>~goal-<hash>" for
  // a free goal (the FNV-1a hash of the goal text and predicates), the task's name otherwise.
  std::string name;
  std::vector<constraints::Formula> predicates;
  std::shared_ptr<llm::Provider> judge;  // null: no judge model (--judge none)
  std::string judge_spec;                // recorded with the verdict
  std::uint64_t judge_seed = 0;
  std::optional<domains::Budget> budget;  // a task file's budget instead of the task's
  GoalCheck goal_check = GoalCheck::kProgrammatic;  // kVlm, kBoth: `judge` is the VLM
  std::shared_ptr<const void>
      keep_alive;  // what the inner instance points into (a task file's Task)
};

// True when `options` changes anything (a goal, predicates, a name, a budget or the goal check).
bool ChangesGoal(const GoalOptions& options);

std::unique_ptr<domains::TaskInstance> WithGoal(std::unique_ptr<domains::TaskInstance> inner,
                                                GoalOptions options);

// The evaluator's view of a tabletop scene (initial state) and of a state after execution
// (poses and speeds from `state`, categories and colours from `scene`). Named points:
// table_center = (0, -0.5, 0), the middle of the protocol's table.
constraints::WorldView TabletopView(const sim::Scene& scene);
constraints::WorldView TabletopView(const sim::Scene& scene, const sim::WorldState& state);

// The evaluator's view of a drawing state (TurtleState JSON): obstacles as objects of category
// "obstacle" (centre (x, y, 0), half sizes (r, r, 0)) and the drawn lines.
constraints::WorldView DrawingView(const Json& turtle_state);

// Judges the final state against `options` as WithGoal's execution does: the predicates on
// `final_view` (with `initial` for Unmoved; null views: not checkable), then the judge model
// on `initial_text` and `final_text`.
domains::GoalResult JudgeGoal(const GoalOptions& options, const std::string& goal,
                              const constraints::WorldView* initial,
                              const constraints::WorldView* final_view,
                              const std::string& initial_text, const std::string& final_text);

// The VLM goal check of a tabletop execution: renders `scene` before (its own poses) and after
// (`final_state`), front and top, 512×384, and asks `options.judge` (JudgeGoalFromPictures).
// judged_by "vlm"; a render failure or an unusable verdict is a judge error (met false).
domains::GoalResult JudgeGoalByVlm(const GoalOptions& options, const std::string& goal,
                                   const sim::Scene& scene, const sim::WorldState& final_state);

// `decided` (the programmatic verdict) combined with `vlm` as options.goal_check says:
// kVlm: the VLM's verdict, kBoth: `decided`; either way details.verdicts holds
// {"programmatic": {met, reason, judged_by} (when one was reached), "vlm": {met, reason,
// judge_error}, "agree": bool (when both exist)} and details.vlm the VLM's own details.
domains::GoalResult CombineGoalVerdicts(GoalCheck check, domains::GoalResult decided,
                                        domains::GoalResult vlm);

}  // namespace ifl::methods
