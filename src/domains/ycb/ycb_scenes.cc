#include "domains/ycb/ycb_scenes.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "domains/blocks/colors.h"
#include "sim/ycb_objects.h"

namespace ifl::ycb {

sim::SceneObject MakeYcbObject(int index, const YcbSpec& spec, double x, double y, double yaw,
                               const sim::YcbShape* shape) {
  const double com_height =
      shape != nullptr ? shape->com_height : sim::PrimitiveYcbShape(spec.kind)->com_height;
  sim::SceneObject o;
  o.name = fmt::format("object_{}", index);
  o.kind = spec.kind;
  o.color = spec.color;
  if (auto rgba = blocks::ColorRgba(spec.color)) o.rgba = *rgba;
  o.pose = Pose::FromXyzRpy(x, y, sim::kTableTopZ + com_height, 0.0, 0.0, yaw);
  return o;
}

Result<sim::Scene> GenerateYcbScene(const std::vector<YcbSpec>& specs, const Aabb& region, Rng& rng,
                                    const std::string& ycb_mesh_dir) {
  std::vector<std::shared_ptr<const sim::YcbShape>> shapes;
  for (const YcbSpec& spec : specs) {
    IFL_ASSIGN_OR_RETURN(auto shape, sim::LoadYcbShape(ycb_mesh_dir, spec.kind));
    shapes.push_back(std::move(shape));
  }
  for (int round = 0; round < kMaxRounds; ++round) {
    sim::Scene scene;
    scene.ycb_mesh_dir = ycb_mesh_dir;
    std::vector<std::vector<Aabb>> boxes;
    bool ok = true;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const double yaw = rng.Uniform(-std::numbers::pi, std::numbers::pi);
      // The object's box at this yaw with its centroid at the origin.
      const sim::YcbShape& shape = *shapes[i];
      const sim::SceneObject at_origin =
          MakeYcbObject(static_cast<int>(i), specs[i], 0, 0, yaw, &shape);
      const Aabb box = ObjectBox(shape, at_origin.pose);
      const Vec3 extent = box.hi - box.lo;
      const Vec3 mid = 0.5 * (box.lo + box.hi);
      const double x0 = region.lo.x() + kOverhang * extent.x();
      const double x1 = region.hi.x() - kOverhang * extent.x();
      const double y0 = region.lo.y() + kOverhang * extent.y();
      const double y1 = region.hi.y() - kOverhang * extent.y();
      if (x0 > x1 || y0 > y1) {
        return MakeError(ErrorCode::kInvalidArgument,
                         fmt::format("{} does not fit in the placement region",
                                     sim::ObjectKindName(specs[i].kind)));
      }
      const double cx = rng.Uniform(x0, x1), cy = rng.Uniform(y0, y1);
      sim::SceneObject o =
          MakeYcbObject(static_cast<int>(i), specs[i], cx - mid.x(), cy - mid.y(), yaw, &shape);
      std::vector<Aabb> pieces = PieceBoxes(shape, o.pose);
      for (const auto& other : boxes) {
        for (const Aabb& a : pieces) {
          for (const Aabb& b : other) ok = ok && !a.Overlaps(b, kSpawnClearance);
        }
      }
      boxes.push_back(std::move(pieces));
      scene.objects.push_back(std::move(o));
    }
    if (ok) return scene;
  }
  return MakeError(ErrorCode::kInternal,
                   fmt::format("no contact-free placement of {} objects in {} rounds", specs.size(),
                               kMaxRounds));
}

Result<sim::Scene> GeneratePackingYcbScene(Rng& rng, const std::string& ycb_mesh_dir) {
  using K = sim::ObjectKind;
  const double sx = 0.8 * (sim::kTableXMax - sim::kTableXMin) / 2;
  const double sy = 0.8 * (sim::kTableYMax - sim::kTableYMin) / 2;
  const Aabb region{Vec3(kTableCenterX - sx, kTableCenterY - sy, 0),
                    Vec3(kTableCenterX + sx, kTableCenterY + sy, 0)};
  IFL_ASSIGN_OR_RETURN(
      sim::Scene scene,
      GenerateYcbScene({{K::kBanana, "yellow"}, {K::kStrawberry, "red"}, {K::kStrawberry, "red"}},
                       region, rng, ycb_mesh_dir));
  sim::Fixture square;
  square.name = kPackingSquareName;
  square.pose = Pose::Translation(Vec3(kTableCenterX, kTableCenterY, 0.0005));
  square.half_extents = Vec3(kPackingHalf, kPackingHalf, 0.0005);
  square.rgba = {0.6, 0.6, 0.6, 1.0};
  square.collides = false;  // drawn only: objects rest on the table inside it
  scene.fixtures.push_back(square);
  return scene;
}

Result<sim::Scene> GenerateStackingYcbScene(Rng& rng, const std::string& ycb_mesh_dir) {
  using K = sim::ObjectKind;
  const Aabb region{Vec3(sim::kTableXMin, sim::kTableYMin, 0),
                    Vec3(sim::kTableXMax, sim::kTableYMax, 0)};
  return GenerateYcbScene({{K::kStrawberry, "red"},
                           {K::kPottedMeatCan, "blue"},
                           {K::kApple, "red"},
                           {K::kPear, "green"},
                           {K::kPowerDrill, "orange"},
                           {K::kBanana, "yellow"}},
                          region, rng, ycb_mesh_dir);
}

}  // namespace ifl::ycb
