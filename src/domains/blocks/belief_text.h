// The belief text a planner sees (protocol §1.2):
//   RavenBelief({"object_0": RavenObject(category="block", color="yellow",
//                pose=[x, y, z, roll, pitch, yaw]), ...})
// on one line, every number printed like Python's str(round(x, 2)).
#pragma once

#include <string>

#include "sim/scene.h"

namespace ifl::blocks {

// Python's str(round(x, 2)): 0.02 -> "0.02", 0.1 -> "0.1", 0 -> "0.0", -0.001 -> "-0.0".
std::string PyRound2(double x);

// "block" or "bowl".
std::string_view CategoryName(sim::ObjectKind kind);

// RavenObject(category="block", color="red", pose=[...]).
std::string ObjectText(const sim::SceneObject& object);

// RavenBelief({...}) over the scene's objects in scene order; fixtures are not part of it.
std::string BeliefText(const sim::Scene& scene);

}  // namespace ifl::blocks
