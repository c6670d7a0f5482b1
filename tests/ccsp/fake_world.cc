#include "fake_world.h"

#include <fmt/format.h>

#include <cmath>

namespace ifl::ccsp::testing {

Result<Plan> FakeProgramGrounder::Ground(const program::ParameterVector& params,
                                         std::uint64_t call_seed) {
  if (calls_) calls_->fetch_add(1);
  return program_(params, call_seed);
}

void FakeTableSimulator::Reset() {
  if (resets_) resets_->fetch_add(1);
  held_.reset();
}

std::vector<Violation> FakeTableSimulator::Step(const Action& action, int /*index*/) {
  for (int i = 0; i < table_.busy_work; ++i) sink_ = std::sin(sink_ + static_cast<double>(i));
  auto one = [](ViolationKind kind, std::string message) {
    return std::vector<Violation>{Violation{kind, std::move(message), {}, {}}};
  };
  if (action.name != "pick" && action.name != "place") {
    return one(ViolationKind::kUnknownAction, fmt::format("[Twin] Unknown action {}", action.name));
  }
  if (action.params.size() != 2 || !std::holds_alternative<double>(action.params[0]) ||
      !std::holds_alternative<double>(action.params[1])) {
    return one(ViolationKind::kBadArguments, "[Twin] Expected two numbers");
  }
  const double x = std::get<double>(action.params[0]);
  const double y = std::get<double>(action.params[1]);
  if (!table_.bounds.Contains(x, y)) {
    return one(ViolationKind::kOutOfBounds, "[Twin] Target out of table bounds");
  }
  std::vector<Violation> collisions;
  for (const Disc& o : table_.obstacles) {
    if (std::hypot(x - o.x, y - o.y) < o.radius) {
      collisions.push_back(Violation{ViolationKind::kCollision,
                                     fmt::format("[Twin] Collision detected between {} object "
                                                 "gripper finger",
                                                 o.name),
                                     {o.name, "gripper finger"},
                                     {}});
    }
  }
  if (!collisions.empty()) return collisions;
  if (action.name == "pick") {
    for (const Disc& b : table_.blocks) {
      if (std::hypot(x - b.x, y - b.y) < b.radius) {
        held_ = b.name;
        return {};
      }
    }
    return one(ViolationKind::kInfeasibleGrasp,
               "[Twin] Infeasible grasp: nothing between the pads");
  }
  if (!held_) return one(ViolationKind::kNotHolding, "[Twin] Place without a held object");
  if (table_.stable_regions) {
    bool stable = false;
    for (const Rect& r : *table_.stable_regions) stable = stable || r.Contains(x, y);
    if (!stable) {
      return one(ViolationKind::kUnstablePlacement,
                 fmt::format("[Twin] Unstable placement of {}", *held_));
    }
  }
  held_.reset();
  return {};
}

Plan PickPlace(double bx, double by, double px, double py) {
  return Plan{Action{"pick", {bx, by}}, Action{"place", {px, py}}};
}

}  // namespace ifl::ccsp::testing
