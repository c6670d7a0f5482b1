// The Arrange-YCB tasks for the registry: YCB-Packing and YCB-Stacking (protocol §3.3, §5.2),
// with the object-named skills pick [object_name, grasp] and place [object_name, grasp, pose].
#pragma once

#include <string_view>
#include <vector>

#include "core/action.h"
#include "core/error.h"
#include "domains/task.h"

namespace ifl::ycb {

// Every action is pick [name, grasp] or place [name, grasp, pose] (names are not checked
// against a scene here; the twin reports unknown names).
Status ValidateYcbPlan(const Plan& plan, std::string_view where);

std::vector<domains::Task> YcbTasks();

}  // namespace ifl::ycb
