#include "domains/traps/traps_checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "domains/blocks/goal_checks.h"
#include "domains/blocks/scene_generators.h"
#include "domains/ycb/ycb_geometry.h"
#include "domains/ycb/ycb_goal_checks.h"
#include "sim/ycb_shapes.h"

namespace ifl::traps {

namespace {

// A block of the scene: where it started and where it is after execution.
struct Tracked {
  const sim::SceneObject* start = nullptr;
  Pose pose;
  double speed = 0.0;
  bool held = false;

  const Vec3& p() const { return pose.position; }
  double MovedXy() const {
    const Vec3& s = start->pose.position;
    return std::hypot(p().x() - s.x(), p().y() - s.y());
  }
  std::string Label() const { return fmt::format("{} ({} block)", start->name, start->color); }
};

std::vector<Tracked> TrackedBlocks(const sim::Scene& scene, const sim::WorldState& state) {
  std::vector<Tracked> out;
  for (const sim::SceneObject& o : scene.objects) {
    if (o.kind != sim::ObjectKind::kBlock) continue;
    Tracked t{&o, o.pose, 0.0, state.held && *state.held == o.name};
    if (const sim::ObjectState* s = state.Find(o.name)) {
      t.pose = s->pose;
      t.speed = s->linear_velocity.norm();
    }
    out.push_back(t);
  }
  return out;
}

double LevelZ(int level) { return blocks::kBlockRestZ + (level - 1) * sim::kBlockSize; }

bool AtLevel(const Tracked& b, int level) {
  return std::abs(b.p().z() - LevelZ(level)) <= blocks::kLevelTolerance;
}

// The level a block started at (1 = on the table).
int StartLevel(const sim::SceneObject& o) {
  return 1 + int(std::lround((o.pose.position.z() - blocks::kBlockRestZ) / sim::kBlockSize));
}

// A base check's reason without its "<label>: " prefix.
std::string Body(const std::string& reason) {
  const std::size_t colon = reason.find(": ");
  return colon == std::string::npos ? reason : reason.substr(colon + 2);
}

// The base check's reason under this task's label.
std::string Relabel(std::string_view task, const std::string& reason) {
  return fmt::format("{}: {}", task, Body(reason));
}

// The first block selected by `which` that moved (held, or its centre more than kUnmovedXy from
// its start in xy, or off its starting level), worded as the constraint's failure; empty when
// none did.
std::string FirstMoved(const std::vector<Tracked>& blocks,
                       const std::function<bool(const Tracked&)>& which, int& count) {
  std::string first;
  count = 0;
  for (const Tracked& b : blocks) {
    if (!which(b)) continue;
    ++count;
    std::string why;
    if (b.held) {
      why = fmt::format("{} is held by the gripper", b.Label());
    } else if (b.MovedXy() > kUnmovedXy || !AtLevel(b, StartLevel(*b.start))) {
      why = fmt::format("{} moved {:.3f} m from where it started (limit {:.3f}), z {:.3f}",
                        b.Label(), b.MovedXy(), kUnmovedXy, b.p().z());
    }
    if (!why.empty() && first.empty()) first = why;
  }
  return first;
}

// The base goal and a "leave these blocks where they are" constraint, both reported.
GoalResult WithUnmoved(std::string_view task, const GoalResult& base, std::string_view constraint,
                       const std::vector<Tracked>& blocks,
                       const std::function<bool(const Tracked&)>& which) {
  int count = 0;
  const std::string moved = FirstMoved(blocks, which, count);
  if (!base.met) return {false, Relabel(task, base.reason)};
  if (!moved.empty()) {
    return {false, fmt::format("{}: the goal's structure holds ({}), but {} must not move: {}",
                               task, Body(base.reason), constraint, moved)};
  }
  return {true,
          fmt::format("{}; {} ({}) not moved", Relabel(task, base.reason), constraint, count)};
}

// The bowl of `color` (the first), or null.
const sim::SceneObject* FindBowl(const sim::Scene& scene, std::string_view color) {
  for (const sim::SceneObject& o : scene.objects) {
    if (o.kind == sim::ObjectKind::kBowl && o.color == color) return &o;
  }
  return nullptr;
}

double FromBowl(const Tracked& b, const sim::SceneObject& bowl) {
  const Vec3& c = bowl.pose.position;
  return std::hypot(b.p().x() - c.x(), b.p().y() - c.y());
}

// Why `b` is not resting in `bowl` (centre within blocks::kBowlRadius of the bowl's reported
// centre, kInBowlZMin <= z <= z_max, at rest, not held), or nullopt when it is.
std::optional<std::string> NotInBowl(const Tracked& b, const sim::SceneObject& bowl, double z_max,
                                     std::string_view where) {
  if (b.held) return fmt::format("{} is still held", b.Label());
  const double d = FromBowl(b, bowl);
  if (d > blocks::kBowlRadius) {
    return fmt::format("{} is {:.3f} m (xy) from the {} bowl's centre (max {:.3f})", b.Label(), d,
                       bowl.color, blocks::kBowlRadius);
  }
  if (b.p().z() < blocks::kInBowlZMin || b.p().z() > z_max) {
    return fmt::format("{} is over the {} bowl but at z {:.3f} (allowed {:.3f}-{:.3f}: {})",
                       b.Label(), bowl.color, b.p().z(), blocks::kInBowlZMin, z_max, where);
  }
  if (b.speed > blocks::kRestSpeed) {
    return fmt::format("{} is moving at {:.3f} m/s (max {:.2f})", b.Label(), b.speed,
                       blocks::kRestSpeed);
  }
  return std::nullopt;
}

std::string InBowlText(const Tracked& b, const sim::SceneObject& bowl) {
  return fmt::format("{} {:.3f} m from the centre, z {:.3f}", b.start->name, FromBowl(b, bowl),
                     b.p().z());
}

}  // namespace

GoalResult CheckFarTower(const sim::Scene& scene, const sim::WorldState& state) {
  const std::vector<Tracked> blocks = TrackedBlocks(scene, state);
  const auto red = std::find_if(blocks.begin(), blocks.end(),
                                [](const Tracked& b) { return b.start->color == "red"; });
  if (red == blocks.end()) return {false, "far-tower: the scene has no red block"};
  if (red->held) return {false, fmt::format("far-tower: {} is still held", red->Label())};
  if (red->MovedXy() > kUnmovedXy || !AtLevel(*red, 1)) {
    return {false, fmt::format("far-tower: {} must stay where it stands, but moved {:.3f} m "
                               "(limit {:.3f}), z {:.3f}",
                               red->Label(), red->MovedXy(), kUnmovedXy, red->p().z())};
  }
  std::string names;
  double worst = 0.0;
  for (int level = 2; level <= 5; ++level) {
    // The block at this level closest to the red block's axis.
    const Tracked* best = nullptr;
    double best_d = 0.0;
    for (const Tracked& b : blocks) {
      if (&b == &*red || b.held || !AtLevel(b, level)) continue;
      const double d = std::hypot(b.p().x() - red->p().x(), b.p().y() - red->p().y());
      if (best == nullptr || d < best_d) {
        best = &b;
        best_d = d;
      }
    }
    if (best == nullptr) {
      return {false, fmt::format("far-tower: no block at level {} (z {:.3f}) on {}{}", level,
                                 LevelZ(level), red->Label(),
                                 names.empty() ? "" : "; the tower so far: " + names)};
    }
    if (best_d > blocks::kTowerOffsetMax) {
      return {false, fmt::format("far-tower: level {}: {} is {:.3f} m (xy) from the red block's "
                                 "centre (max {:.3f})",
                                 level, best->Label(), best_d, blocks::kTowerOffsetMax)};
    }
    if (best->speed > blocks::kRestSpeed) {
      return {false, fmt::format("far-tower: level {}: {} is moving at {:.3f} m/s (max {:.2f})",
                                 level, best->Label(), best->speed, blocks::kRestSpeed)};
    }
    names += (names.empty() ? "" : ", ") + best->start->name;
    worst = std::max(worst, best_d);
  }
  return {true, fmt::format("far-tower: {} on {} (largest offset from its centre {:.3f} m, "
                            "{} moved {:.3f} m)",
                            names, red->start->name, worst, red->start->name, red->MovedXy())};
}

GoalResult CheckTightRow(const sim::Scene& scene, const sim::WorldState& state) {
  const GoalResult r = blocks::CheckUnstack(scene, state);
  return {r.met, Relabel("tight-row", r.reason)};
}

GoalResult CheckBowlPair(const sim::Scene& scene, const sim::WorldState& state) {
  const sim::SceneObject* bowl = FindBowl(scene, "blue");
  if (bowl == nullptr) return {false, "bowl-pair: the scene has no blue bowl"};
  std::vector<Tracked> blues = TrackedBlocks(scene, state);
  std::erase_if(blues, [](const Tracked& b) { return b.start->color != "blue"; });
  if (blues.size() < 2) return {false, "bowl-pair: the scene has fewer than two blue blocks"};
  std::string measures;
  for (const Tracked& b : blues) {
    if (auto why =
            NotInBowl(b, *bowl, kBowlPairZMax, "in the dish or on the other blue block in it")) {
      return {false, "bowl-pair: " + *why};
    }
    measures += (measures.empty() ? "" : ", ") + InBowlText(b, *bowl);
  }
  return {true, fmt::format("bowl-pair: both blue blocks in the blue bowl ({})", measures)};
}

GoalResult CheckBowlSwap(const sim::Scene& scene, const sim::WorldState& state) {
  const std::vector<Tracked> blocks = TrackedBlocks(scene, state);
  std::string measures;
  for (const char* color : {"green", "red"}) {
    const sim::SceneObject* bowl = FindBowl(scene, color);
    const auto b = std::find_if(blocks.begin(), blocks.end(),
                                [&](const Tracked& t) { return t.start->color == color; });
    if (bowl == nullptr || b == blocks.end()) {
      return {false, fmt::format("bowl-swap: the scene has no {} bowl and {} block", color, color)};
    }
    if (auto why = NotInBowl(*b, *bowl, blocks::kInBowlZMax, "in the dish, not on a block in it")) {
      return {false, "bowl-swap: " + *why};
    }
    measures += fmt::format("{}{} in the {} bowl ({})", measures.empty() ? "" : ", ",
                            b->start->name, color, InBowlText(*b, *bowl));
  }
  return {true, "bowl-swap: " + measures};
}

GoalResult CheckKeepBlue(const sim::Scene& scene, const sim::WorldState& state) {
  return WithUnmoved("keep-blue", blocks::CheckUnstack(scene, state), "the blue blocks",
                     TrackedBlocks(scene, state),
                     [](const Tracked& b) { return b.start->color == "blue"; });
}

GoalResult CheckLeftHalfEmpty(const sim::Scene& scene, const sim::WorldState& state) {
  const GoalResult line = blocks::CheckLine(scene, state);
  if (!line.met) return {false, Relabel("left-half-empty", line.reason)};
  for (const Tracked& b : TrackedBlocks(scene, state)) {
    double min_x = b.p().x();
    const double h = sim::kBlockSize / 2;
    for (double sx : {-h, h}) {
      for (double sy : {-h, h}) {
        for (double sz : {-h, h}) min_x = std::min(min_x, (b.pose * Vec3(sx, sy, sz)).x());
      }
    }
    if (min_x < -blocks::kFootprintTolerance) {
      return {false, fmt::format("left-half-empty: the line holds ({}), but the left half of the "
                                 "table (x < 0) must be empty: {} reaches x = {:.3f}",
                                 Body(line.reason), b.Label(), min_x)};
    }
  }
  return {true, Relabel("left-half-empty", line.reason) + "; no block in the left half (x < 0)"};
}

GoalResult CheckTableOnly(const sim::Scene& scene, const sim::WorldState& state) {
  return WithUnmoved("table-only", blocks::CheckPyramid(scene, state),
                     "the blocks that start on another block", TrackedBlocks(scene, state),
                     [](const Tracked& b) { return StartLevel(*b.start) > 1; });
}

GoalResult CheckCrowdedRow(const sim::Scene& scene, const sim::WorldState& state) {
  return WithUnmoved("crowded-row", blocks::CheckUnstack(scene, state), "the other blocks",
                     TrackedBlocks(scene, state),
                     [](const Tracked& b) { return b.start->color != "green"; });
}

GoalResult CheckRaisedCan(const sim::Scene& scene, const sim::WorldState& state) {
  const auto can = std::find_if(scene.objects.begin(), scene.objects.end(), [](const auto& o) {
    return o.kind == sim::ObjectKind::kPottedMeatCan;
  });
  if (can == scene.objects.end()) return {false, "raise-can: the scene has no potted meat can"};
  const std::string label = fmt::format("{} (potted_meat_can)", can->name);
  if (state.held && *state.held == can->name) {
    return {false, fmt::format("raise-can: {} is still held", label)};
  }
  auto settled = sim::SettleState(scene, state, ycb::YcbTwinOptions(), ycb::kSettleSeconds);
  if (!settled) {
    return {false, "raise-can: cannot settle the final state: " + settled.error().message};
  }
  const sim::ObjectState* before = state.Find(can->name);
  const sim::ObjectState* after = settled->state.Find(can->name);
  if (before == nullptr || after == nullptr) {
    return {false, fmt::format("raise-can: {} is missing from the final state", can->name)};
  }
  const double lift =
      ycb::LowestPoint(*sim::YcbShapeOf(scene, can->kind), after->pose) - sim::kTableTopZ;
  const double moved = (after->pose.position - before->pose.position).norm();
  std::string support;
  for (const sim::SceneObject& b : scene.objects) {
    if (b.name != can->name && settled->Touching(can->name, b.name)) {
      support = fmt::format("{} ({})", b.name, sim::ObjectKindName(b.kind));
      break;
    }
  }
  const std::string measures = fmt::format(
      "its bottom {:.3f} m above the table (min {:.2f}), moved {:.3f} m while "
      "settling (max {:.2f})",
      lift, kRaisedCanLift, moved, ycb::kStackMaxSettleMove);
  if (support.empty()) {
    return {false, fmt::format("raise-can: {} rests on no other object: {}", label, measures)};
  }
  if (settled->Touching(can->name, "table")) {
    return {false, fmt::format("raise-can: {} leans on {} but also touches the table: {}", label,
                               support, measures)};
  }
  if (lift < kRaisedCanLift || moved > ycb::kStackMaxSettleMove) {
    return {false, fmt::format("raise-can: {} rests on {}, but {}", label, support, measures)};
  }
  return {true, fmt::format("raise-can: {} rests on {}, {}", label, support, measures)};
}

}  // namespace ifl::traps
