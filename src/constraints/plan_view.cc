#include "constraints/plan_view.h"

#include <cmath>
#include <limits>
#include <optional>
#include <variant>

namespace ifl::constraints {

namespace {

// The twin's pick: the tip goes to z - 0.005 and attaches objects within 0.025 m of it.
constexpr double kTipDrop = 0.005;
constexpr double kAttachRadius = 0.025;
constexpr double kReleaseLift = 0.02;

std::optional<Vec3> PointParam(const Action& a) {
  if (a.params.size() != 3) return std::nullopt;
  Vec3 p;
  for (int i = 0; i < 3; ++i) {
    const double* v = std::get_if<double>(&a.params[static_cast<std::size_t>(i)]);
    if (v == nullptr) return std::nullopt;
    p[i] = *v;
  }
  return p;
}

// Drops `o` onto the highest support under its centre (an object top or the table).
void Drop(WorldView& w, ObjectView& o) {
  double support = w.table_z;
  for (const ObjectView& other : w.objects) {
    if (&other == &o) continue;
    const bool under = std::abs(other.center.x() - o.center.x()) <= other.half_extents.x() &&
                       std::abs(other.center.y() - o.center.y()) <= other.half_extents.y();
    if (under && other.center.z() < o.center.z() && other.Top() > support) {
      support = other.Top();
    }
  }
  o.center.z() = support + o.half_extents.z();
}

}  // namespace

PlanReading ReadPlan(const Plan& plan, const WorldView& initial) {
  PlanReading r;
  r.predicted = initial;
  WorldView& w = r.predicted;
  w.held.reset();
  Vec3 pick_tip = Vec3::Zero();
  bool has_pick_tip = false;
  for (const Action& a : plan) {
    PlanStepView step{a.name, {}};
    const std::string* name =
        a.params.empty() ? nullptr : std::get_if<std::string>(&a.params.front());
    if (a.name == "draw_line" && a.params.size() == 4) {
      Segment s;
      bool ok = true;
      for (int i = 0; i < 4; ++i) {
        const double* v = std::get_if<double>(&a.params[static_cast<std::size_t>(i)]);
        if (v == nullptr) {
          ok = false;
          break;
        }
        (i < 2 ? s.a : s.b)[i % 2] = *v;
      }
      if (ok) w.lines.push_back(s);
    } else if (a.name == "pick") {
      if (name != nullptr) {
        if (w.Find(*name) != nullptr) {
          step.objects.push_back(*name);
          w.held = *name;
        }
      } else if (std::optional<Vec3> p = PointParam(a)) {
        const Vec3 tip = *p - Vec3(0, 0, kTipDrop);
        const ObjectView* best = nullptr;
        double best_d = std::numeric_limits<double>::infinity();
        for (const ObjectView& o : w.objects) {
          const double d = (o.center - tip).norm();
          if (o.category != "bowl" && d <= kAttachRadius && d < best_d) {
            best = &o;
            best_d = d;
          }
        }
        if (best != nullptr) {
          step.objects.push_back(best->name);
          w.held = best->name;
          pick_tip = tip;
          has_pick_tip = true;
        }
      }
    } else if (a.name == "place" && w.held) {
      for (ObjectView& o : w.objects) {
        if (o.name != *w.held) continue;
        if (name != nullptr && *name == o.name && a.params.size() == 3) {
          if (const Pose* pose = std::get_if<Pose>(&a.params[2])) {
            o.center.x() = pose->position.x();
            o.center.y() = pose->position.y();
            step.objects.push_back(o.name);
          }
        } else if (std::optional<Vec3> p = PointParam(a); p && has_pick_tip) {
          o.center += (*p + Vec3(0, 0, kReleaseLift)) - pick_tip;
          step.objects.push_back(o.name);
        }
        if (!step.objects.empty()) {
          Drop(w, o);
          w.held.reset();
          has_pick_tip = false;
        }
        break;
      }
    }
    r.plan.steps.push_back(std::move(step));
  }
  return r;
}

}  // namespace ifl::constraints
