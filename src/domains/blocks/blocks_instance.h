// The TaskInstance of a tabletop Task (Arrange-Blocks and Arrange-YCB): belief text and the
// task's program API (Task::program_api) of the observed scene, the task's simulators
// (Task::make_simulator, else sim::Twin) and sim::Execute on the true scene, and the Task's
// goal check.
#pragma once

#include <cstdint>
#include <memory>

#include "core/error.h"
#include "domains/task.h"
#include "domains/task_instance.h"
#include "sim/scene.h"

namespace ifl::blocks {

// The TaskInfo of a tabletop task: suites {task.suite, task.domain}.
domains::TaskInfo TabletopInfo(const domains::Task& task);

// Builds the twin model once (shared by every simulator the instance makes). `task` must
// outlive the instance (registry tasks are static).
Result<std::unique_ptr<domains::TaskInstance>> MakeTabletopInstance(const domains::Task& task,
                                                                    sim::Scene scene,
                                                                    std::uint64_t seed,
                                                                    const domains::InstanceOptions& options = {});

}  // namespace ifl::blocks
