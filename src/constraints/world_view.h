// The world state as the constraint evaluator sees it: named objects with a category, a colour,
// a centre and the half sizes of their world-frame axis-aligned box, plus named points
// (table_center). The constraints module defines it so that it depends on nothing above core;
// higher layers fill it from their own state (methods/goal_view.h fills it from a tabletop
// scene and a sim::WorldState).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.h"

namespace ifl::constraints {

struct ObjectView {
  std::string name;                  // "object_3"
  std::string category;              // "block", "bowl", "banana", ...
  std::string color;                 // "red"
  Vec3 center = Vec3::Zero();        // centre of the object's box (world frame, m)
  Vec3 half_extents = Vec3::Zero();  // half sizes of its world-frame axis-aligned box
  std::optional<double> speed;       // linear speed (m/s) when the state has velocities

  double Bottom() const { return center.z() - half_extents.z(); }
  double Top() const { return center.z() + half_extents.z(); }
};

// A drawn line of the drawing domain (canvas units, z = 0).
struct Segment {
  Vec3 a = Vec3::Zero();
  Vec3 b = Vec3::Zero();
};

struct WorldView {
  std::vector<ObjectView>
      objects;                 // drawing: obstacles (category "obstacle", half sizes (r, r, 0))
  std::vector<Segment> lines;  // drawing: the drawn lines
  std::map<std::string, Vec3> points;  // named points, e.g. "table_center"
  double table_z = 0.0;                // the table top ("table" as a support)
  std::optional<std::string> held;     // the object in the gripper, if any

  const ObjectView* Find(const std::string& name) const {
    for (const ObjectView& o : objects) {
      if (o.name == name) return &o;
    }
    return nullptr;
  }
};

// A grounded plan as the plan predicates see it (Before, After, Order, ActionCount, Moves,
// MovedCount): per step the action's name and the objects it acts on (the picked or placed
// object; none for a drawn line). constraints/plan_view.h reads it from a Plan.
struct PlanStepView {
  std::string action;                // "pick", "place", "draw_line"
  std::vector<std::string> objects;  // the objects the step acts on
};

struct PlanView {
  std::vector<PlanStepView> steps;
};

}  // namespace ifl::constraints
