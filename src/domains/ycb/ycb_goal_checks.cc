#include "domains/ycb/ycb_goal_checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "domains/ycb/ycb_geometry.h"
#include "domains/ycb/ycb_scenes.h"

namespace ifl::ycb {

namespace {

std::string Label(const sim::SceneObject& o) {
  return fmt::format("{} ({})", o.name, sim::ObjectKindName(o.kind));
}

}  // namespace

sim::TwinOptions YcbTwinOptions() {
  sim::TwinOptions o;
  o.stability_check = true;  // the YCB placement check is always on (protocol §3.4)
  o.drift_threshold = 0.1;
  o.drift_rot_scale = 0.01;
  o.palm_bar = false;
  o.grasp_pick_offset = -0.015;
  return o;
}

domains::GoalResult CheckPackingYcb(const sim::Scene& scene, const sim::WorldState& state) {
  if (state.held) {
    return {false, fmt::format("{} is still held by the gripper", *state.held)};
  }
  auto settled = sim::SettleState(scene, state, YcbTwinOptions(), kSettleSeconds);
  if (!settled) return {false, "cannot settle the final state: " + settled.error().message};
  std::string offsets;
  for (const sim::SceneObject& o : scene.objects) {
    if (!sim::IsYcb(o.kind)) continue;
    const sim::ObjectState* s = settled->state.Find(o.name);
    if (s == nullptr) return {false, fmt::format("{} is missing from the final state", o.name)};
    const double dx = s->pose.position.x() - kTableCenterX;
    const double dy = s->pose.position.y() - kTableCenterY;
    const double out_x = std::abs(dx) - kPackingHalf, out_y = std::abs(dy) - kPackingHalf;
    if (out_x > 0 || out_y > 0) {
      const bool x_worse = out_x >= out_y;
      return {false, fmt::format("{} is {:.3f} m outside the 0.06 square in {} ({} = {:+.3f} from "
                                 "the centre)",
                                 Label(o), x_worse ? out_x : out_y, x_worse ? "x" : "y",
                                 x_worse ? "dx" : "dy", x_worse ? dx : dy)};
    }
    // The goal text does not forbid stacking: an item may rest on the table or on another item
    // (whose centre is then checked in its own turn).
    std::string support;
    if (!settled->Touching(o.name, "table")) {
      for (const sim::SceneObject& b : scene.objects) {
        if (b.name != o.name && sim::IsYcb(b.kind) && settled->Touching(o.name, b.name)) {
          support = b.name;
          break;
        }
      }
      if (support.empty()) {
        return {false, fmt::format("{} is inside the square but rests on nothing (its bottom is "
                                   "{:.3f} m above the table)",
                                   Label(o), LowestPoint(*sim::YcbShapeOf(scene, o.kind), s->pose))};
      }
    }
    offsets += fmt::format("{}{} dx {:+.3f} dy {:+.3f}{}", offsets.empty() ? "" : ", ", o.name, dx,
                           dy, support.empty() ? "" : " on " + support);
  }
  return {true, "every object rests within 0.06 of the centre: " + offsets};
}

domains::GoalResult CheckStackingYcb(const sim::Scene& scene, const sim::WorldState& state) {
  auto settled = sim::SettleState(scene, state, YcbTwinOptions(), kSettleSeconds);
  if (!settled) return {false, "cannot settle the final state: " + settled.error().message};
  std::string nearest;  // the best failed candidate, for the reason
  for (const sim::SceneObject& o : scene.objects) {
    if (!sim::IsYcb(o.kind)) continue;
    if (state.held && *state.held == o.name) continue;
    const sim::ObjectState* before = state.Find(o.name);
    const sim::ObjectState* after = settled->state.Find(o.name);
    if (before == nullptr || after == nullptr) continue;
    const double lift = LowestPoint(*sim::YcbShapeOf(scene, o.kind), after->pose) - sim::kTableTopZ;
    const double moved = (after->pose.position - before->pose.position).norm();
    std::string support;
    for (const sim::SceneObject& b : scene.objects) {
      if (b.name != o.name && settled->Touching(o.name, b.name)) {
        support = b.name;
        break;
      }
    }
    if (support.empty()) continue;
    const sim::SceneObject* base = scene.Find(support);
    if (settled->Touching(o.name, "table") || lift < kStackMinLift) {
      if (nearest.empty()) {
        nearest = fmt::format("{} leans on {} but also rests on the table", Label(o), Label(*base));
      }
      continue;
    }
    if (moved > kStackMaxSettleMove) {
      nearest = fmt::format("{} ends on {} but slid {:.3f} m while settling (limit {:.2f})",
                            Label(o), Label(*base), moved, kStackMaxSettleMove);
      continue;
    }
    return {true, fmt::format("{} rests on {}, its bottom {:.3f} m above the table, and moved "
                              "{:.3f} m while settling",
                              Label(o), Label(*base), lift, moved)};
  }
  if (!nearest.empty()) return {false, "no object rests on another: " + nearest};
  return {false, "no object rests on another: every object touches only the table"};
}

}  // namespace ifl::ycb
