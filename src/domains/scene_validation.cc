#include "domains/scene_validation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "domains/object_box.h"

namespace ifl::domains {

namespace {

Error SceneError(std::string_view where, std::size_t i, std::string message) {
  return Error{ErrorCode::kInvalidArgument, std::move(message),
               fmt::format("{}.objects[{}]", where, i)};
}

// Overlap depth of two boxes on each axis; positive on all three means they interpenetrate.
Vec3 Overlap(const ObjectBox& a, const ObjectBox& b) {
  Vec3 d;
  for (int k = 0; k < 3; ++k) {
    d[k] = a.half_extents[k] + b.half_extents[k] - std::abs(a.center[k] - b.center[k]);
  }
  return d;
}

// A coordinate in metres for a message: millimetres, or 4 significant digits when it is huge.
std::string Metres(double v) {
  return std::abs(v) < 1e6 ? fmt::format("{:.3f}", v) : fmt::format("{:.4g}", v);
}

}  // namespace

Status ValidateTabletopScene(const sim::Scene& scene, std::string_view where) {
  if (scene.objects.empty()) {
    return MakeError(ErrorCode::kInvalidArgument, "the scene has no objects",
                     fmt::format("{}.objects", where));
  }
  if (int(scene.objects.size()) > kMaxSceneObjects) {
    return MakeError(
        ErrorCode::kInvalidArgument,
        fmt::format("{} objects; a scene holds at most {}", scene.objects.size(), kMaxSceneObjects),
        fmt::format("{}.objects", where));
  }
  std::vector<ObjectBox> boxes;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const sim::SceneObject& o = scene.objects[i];
    const Vec3& p = o.pose.position;
    if (!p.allFinite() || !o.pose.orientation.coeffs().allFinite()) {
      return std::unexpected(
          SceneError(where, i, fmt::format("{}: the pose is not finite", o.name)));
    }
    if (p.x() < sim::kTableXMin || p.x() > sim::kTableXMax || p.y() < sim::kTableYMin ||
        p.y() > sim::kTableYMax) {
      return std::unexpected(
          SceneError(where, i,
                     fmt::format("{} at ({}, {}) is off the table (x in [{}, {}], y in [{}, {}])",
                                 o.name, Metres(p.x()), Metres(p.y()), sim::kTableXMin,
                                 sim::kTableXMax, sim::kTableYMin, sim::kTableYMax)));
    }
    boxes.push_back(BoxOf(o.kind, o.pose));
    if (boxes.back().center.z() - boxes.back().half_extents.z() <
        sim::kTableTopZ - kPenetrationTolerance) {
      return std::unexpected(SceneError(
          where, i,
          fmt::format(
              "{} reaches {:.4f} m below the table top", o.name,
              sim::kTableTopZ - (boxes.back().center.z() - boxes.back().half_extents.z()))));
    }
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const sim::SceneObject& a = scene.objects[i];
      const sim::SceneObject& b = scene.objects[j];
      // Objects rest in bowls: a bowl's box is its dish, so only its floor can be penetrated.
      if (a.kind == sim::ObjectKind::kBowl || b.kind == sim::ObjectKind::kBowl) continue;
      const Vec3 d = Overlap(boxes[i], boxes[j]);
      if ((d.array() > kPenetrationTolerance).all()) {
        return std::unexpected(SceneError(
            where, j,
            fmt::format("{} and {} interpenetrate by {:.4f} m", a.name, b.name, d.minCoeff())));
      }
    }
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    // Bowls are fixed to the table in the twin (their reported pose is the dish centre).
    if (scene.objects[i].kind == sim::ObjectKind::kBowl) continue;
    const double bottom = boxes[i].center.z() - boxes[i].half_extents.z();
    if (bottom - sim::kTableTopZ <= kFloatTolerance) continue;
    bool supported = false;
    for (std::size_t j = 0; j < boxes.size() && !supported; ++j) {
      if (j == i) continue;
      const Vec3 d = Overlap(boxes[i], boxes[j]);
      const double top = boxes[j].center.z() + boxes[j].half_extents.z();
      const bool under = d.x() > 0 && d.y() > 0 && top <= bottom + kPenetrationTolerance + 1e-9;
      if (under && bottom - top <= kFloatTolerance) supported = true;
      // Something resting in a bowl is held by its dish.
      if (scene.objects[j].kind == sim::ObjectKind::kBowl && d.x() > 0 && d.y() > 0 &&
          bottom <= top + kFloatTolerance) {
        supported = true;
      }
    }
    for (const sim::Fixture& f : scene.fixtures) {
      const double top = f.pose.position.z() + f.half_extents.z();
      if (std::abs(bottom - top) <= kFloatTolerance) supported = true;
    }
    if (!supported) {
      return std::unexpected(SceneError(
          where, i,
          fmt::format("{} floats: its bottom is {} m above the table with nothing under it "
                      "(refused; rest it on the table or on another object)",
                      scene.objects[i].name,
                      std::abs(bottom) < 1e6 ? fmt::format("{:.4f}", bottom - sim::kTableTopZ)
                                             : Metres(bottom - sim::kTableTopZ))));
    }
  }
  return {};
}

Status ValidateDrawingScene(const drawing::TurtleState& scene, std::string_view where) {
  if (int(scene.obstacles.size()) > kMaxSceneObjects) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("{} obstacles; a scene holds at most {}", scene.obstacles.size(),
                                 kMaxSceneObjects),
                     fmt::format("{}.obstacles", where));
  }
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const drawing::Obstacle& o = scene.obstacles[i];
    if (o.x_pos - o.radius < 0 || o.x_pos + o.radius > 100 || o.y_pos - o.radius < 0 ||
        o.y_pos + o.radius > 100) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("{} (centre ({}, {}), radius {}) leaves the canvas [0, 100]²",
                                   o.name, o.x_pos, o.y_pos, o.radius),
                       fmt::format("{}.obstacles[{}]", where, i));
    }
  }
  return {};
}

}  // namespace ifl::domains
