// The TaskInstance of a drawing task (star, arrow, letters, enclosed): TurtleState text and the
// drawing program API of the observed scene, planar or embodied twins of the true scene, and
// execution as a replay of the lines on the canvas followed by the task's goal check.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "domains/drawing/drawing_task.h"
#include "domains/drawing/embodied_drawing_twin.h"
#include "domains/drawing/turtle_state.h"
#include "domains/task_instance.h"

namespace ifl::drawing {

// name, domain "drawing", suites {"paper", "drawing"}, the protocol's goal text, and the
// drawing budget (10000 samples in both the protocol and the paper, 50 executed actions).
domains::TaskInfo DrawingInfo(DrawingGoal goal);

std::unique_ptr<domains::TaskInstance> MakeDrawingInstance(DrawingGoal goal, TurtleState scene,
                                                           std::uint64_t seed,
                                                           const domains::InstanceOptions& options);

// A drawing task beyond the paper's four (the traps suite's far-canvas): its info, the goal
// check of the final state, and the embodied twin's options (where the canvas lies).
struct DrawingTaskSpec {
  domains::TaskInfo info;
  std::function<GoalCheck(const TurtleState& state)> check;
  EmbodiedOptions embodied_options;
};
std::unique_ptr<domains::TaskInstance> MakeDrawingInstance(DrawingTaskSpec spec, TurtleState scene,
                                                           std::uint64_t seed,
                                                           const domains::InstanceOptions& options);

}  // namespace ifl::drawing
