// A grounded plan step: a skill name and typed parameters, as returned by a plan program
// (`Action("pick", [x, y, z])`, `Action("place", ["object_2", grasp, pose])`).
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "core/json.h"
#include "core/pose.h"

namespace ifl {

// A parameter is a number, a name, or a pose (grasps and placement poses in the YCB domain).
using ActionParam = std::variant<double, std::string, Pose>;

struct Action {
  std::string name;
  std::vector<ActionParam> params;

  // The protocol's text form: pick([0.05, -0.4, 0.02]).
  std::string ToString() const;
  bool operator==(const Action&) const = default;
};

using Plan = std::vector<Action>;

// JSON: {"name": "pick", "params": [0.05, -0.4, 0.02]}; a pose is
// {"pose": [x, y, z, roll, pitch, yaw]}.
Json ToJson(const Action& action);
Result<Action> ActionFromJson(const Json& j, std::string_view where);
Json ToJson(const Plan& plan);
// Accepts a JSON array of actions, or {"plan": [...]}.
Result<Plan> PlanFromJson(const Json& j, std::string_view where);

}  // namespace ifl
