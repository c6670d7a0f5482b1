#include "domains/blocks/program_api.h"

#include <string>

#include "domains/blocks/belief_text.h"

namespace ifl::blocks {

Json ProgramInitialState(const sim::Scene& scene) {
  Json objects = Json::array();
  for (const sim::SceneObject& o : scene.objects) {
    const auto rpy = o.pose.Euler();
    objects.push_back({{"name", o.name},
                       {"category", CategoryName(o.kind)},
                       {"color", o.color},
                       {"pose",
                        {o.pose.position.x(), o.pose.position.y(), o.pose.position.z(), rpy[0],
                         rpy[1], rpy[2]}}});
  }
  return Json{{"objects", std::move(objects)}};
}

domains::ProgramApi MakeProgramApi(const sim::Scene& scene) {
  std::string source(domains::ProgramApiPrelude());
  source += "\n\n";
  source += ProgramApiSource();
  return domains::ProgramApi{"blocks", std::move(source), ProgramInitialState(scene)};
}

}  // namespace ifl::blocks
