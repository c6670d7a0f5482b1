// The compounds are fitted by hand to the protocol's mesh numbers (§3.2); docs/ycb.md lists
// the fit. Bounds are the raw ply bounds minus the centroid.
#include "sim/ycb_objects.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace ifl::sim {

namespace {

using Shape = YcbPiece::Shape;

YcbPiece Box(double x, double y, double z, double hx, double hy, double hz, double yaw = 0.0) {
  return {Shape::kBox, Vec3(x, y, z), yaw, Vec3(hx, hy, hz)};
}
YcbPiece Sphere(double x, double y, double z, double r) {
  return {Shape::kSphere, Vec3(x, y, z), 0.0, Vec3(r, 0, 0)};
}

YcbObjectInfo Make(ObjectKind kind, std::string_view category, std::string_view folder,
                   std::string_view color, Vec3 raw_min, Vec3 raw_max, Vec3 centroid, double mass,
                   std::vector<YcbPiece> pieces) {
  YcbObjectInfo o;
  o.kind = kind;
  o.category = category;
  o.folder = folder;
  o.color = color;
  o.extents = raw_max - raw_min;
  o.bounds_min = raw_min - centroid;
  o.bounds_max = raw_max - centroid;
  o.com_height = -o.bounds_min.z();
  o.mass = mass;
  o.pieces = std::move(pieces);
  return o;
}

// Banana: a middle segment and two end segments bent by 61.5° towards +x (the mesh AABB is
// 0.109 wide because of the curve), 0.037 thick.
constexpr double kBananaBend = 1.0736;

std::vector<YcbObjectInfo> BuildTable() {
  std::vector<YcbObjectInfo> t;
  t.push_back(Make(ObjectKind::kBanana, "banana", "011_banana", "yellow",
                   Vec3(-0.0430, -0.0966, -0.0004), Vec3(0.0659, 0.0819, 0.0363),
                   Vec3(-0.0099, 0.0041, 0.0171), 0.066,
                   {Box(-0.0151, -0.01145, 0.00085, 0.018, 0.030, 0.01835),
                    Box(0.02653, 0.04114, 0.00085, 0.016, 0.04737, 0.01835, -kBananaBend),
                    Box(0.02653, -0.06401, 0.00085, 0.016, 0.04737, 0.01835, kBananaBend)}));
  // Strawberry: a sphere on a 1.8 cm flat base (the base keeps it from rolling).
  t.push_back(Make(ObjectKind::kStrawberry, "strawberry", "012_strawberry", "red",
                   Vec3(-0.0235, -0.0069, -0.0002), Vec3(0.0217, 0.0384, 0.0455),
                   Vec3(-0.0015, 0.0154, 0.0211), 0.018,
                   {Sphere(0.0006, 0.00035, 0.00155, 0.02285),
                    Box(0.0006, 0.00035, -0.0193, 0.009, 0.009, 0.002)}));
  // Potted meat can: upright, one box.
  t.push_back(Make(ObjectKind::kPottedMeatCan, "potted_meat_can", "010_potted_meat_can", "blue",
                   Vec3(-0.0838, -0.0566, -0.0032), Vec3(0.0183, 0.0035, 0.0804),
                   Vec3(-0.0328, -0.0264, 0.0378), 0.370,
                   {Box(0.00005, -0.00015, 0.0008, 0.05105, 0.03005, 0.0418)}));
  t.push_back(Make(ObjectKind::kApple, "apple", "013_apple", "red", Vec3(-0.0369, -0.0412, -0.0004),
                   Vec3(0.0386, 0.0337, 0.0715), Vec3(0.0013, -0.0039, 0.0363), 0.068,
                   {Sphere(-0.00045, 0.00015, -0.00075, 0.03595),
                    Box(-0.00045, 0.00015, -0.0347, 0.015, 0.015, 0.002)}));
  // Pear lying on its side along y: body sphere, neck sphere, flat base.
  t.push_back(
      Make(ObjectKind::kPear, "pear", "016_pear", "green", Vec3(-0.0666, -0.0322, -0.0002),
           Vec3(0.0000, 0.0682, 0.0655), Vec3(-0.0325, 0.0111, 0.0300), 0.049,
           {Sphere(-0.0008, -0.01045, 0.00265, 0.03285), Sphere(-0.0008, 0.0361, -0.0092, 0.021),
            Box(-0.0008, 0.005, -0.0282, 0.012, 0.030, 0.002)}));
  // Power drill lying flat: barrel along x, handle along -y, battery pack at the handle's end.
  t.push_back(Make(ObjectKind::kPowerDrill, "power_drill", "035_power_drill", "orange",
                   Vec3(-0.1381, -0.0832, -0.0032), Vec3(0.0461, 0.1043, 0.0541),
                   Vec3(-0.0307, 0.0244, 0.0236), 0.895,
                   {Box(-0.0153, 0.0524, 0.00185, 0.0921, 0.0275, 0.02865),
                    Box(0.018, -0.02505, -0.0038, 0.0225, 0.04995, 0.023),
                    Box(0.0268, -0.0913, 0.00185, 0.05, 0.0163, 0.02865)}));
  return t;
}

const std::vector<YcbObjectInfo>& Table() {
  static const std::vector<YcbObjectInfo> table = BuildTable();
  return table;
}

}  // namespace

const YcbObjectInfo& YcbInfo(ObjectKind kind) {
  for (const auto& o : Table()) {
    if (o.kind == kind) return o;
  }
  IFL_CHECK(false, "not a YCB kind: {}", ObjectKindName(kind));
  return Table().front();
}

const std::vector<ObjectKind>& YcbKinds() {
  static const std::vector<ObjectKind> kinds = [] {
    std::vector<ObjectKind> k;
    for (const auto& o : Table()) k.push_back(o.kind);
    return k;
  }();
  return kinds;
}

void PiecesAabb(const std::vector<YcbPiece>& pieces, Vec3& lo, Vec3& hi) {
  lo = Vec3::Constant(1e9);
  hi = Vec3::Constant(-1e9);
  for (const auto& p : pieces) {
    Vec3 half;
    if (p.shape == Shape::kSphere) {
      half = Vec3::Constant(p.half_extents.x());
    } else {
      const double c = std::abs(std::cos(p.yaw)), s = std::abs(std::sin(p.yaw));
      half = Vec3(c * p.half_extents.x() + s * p.half_extents.y(),
                  s * p.half_extents.x() + c * p.half_extents.y(), p.half_extents.z());
    }
    lo = lo.cwiseMin(p.position - half);
    hi = hi.cwiseMax(p.position + half);
  }
}

}  // namespace ifl::sim
