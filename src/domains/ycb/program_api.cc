#include "domains/ycb/program_api.h"

#include <string>

#include "sim/ycb_shapes.h"

namespace ifl::ycb {

Json ProgramInitialState(const sim::Scene& scene) {
  Json objects = Json::array();
  for (const sim::SceneObject& o : scene.objects) {
    const auto rpy = o.pose.Euler();
    Vec3 lo = Vec3::Constant(-sim::kBlockSize / 2);
    Vec3 hi = Vec3::Constant(sim::kBlockSize / 2);
    if (sim::IsYcb(o.kind)) {
      const auto shape = sim::YcbShapeOf(scene, o.kind);
      lo = shape->bounds_min;
      hi = shape->bounds_max;
    }
    const Vec3 extent = hi - lo;
    objects.push_back(
        {{"name", o.name},
         {"category", sim::ObjectKindName(o.kind)},
         {"color", o.color},
         {"pose",
          {o.pose.position.x(), o.pose.position.y(), o.pose.position.z(), rpy[0], rpy[1], rpy[2]}},
         {"extent", {extent.x(), extent.y(), extent.z()}},
         {"bottom_offset", -lo.z()},
         {"top_offset", hi.z()}});
  }
  return Json{{"objects", std::move(objects)}};
}

domains::ProgramApi MakeProgramApi(const sim::Scene& scene) {
  std::string source(domains::ProgramApiPrelude());
  source += "\n\n";
  source += ProgramApiSource();
  return domains::ProgramApi{"ycb", std::move(source), ProgramInitialState(scene)};
}

}  // namespace ifl::ycb
