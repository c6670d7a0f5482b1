#include "domains/blocks/belief_text.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ifl::blocks {

std::string PyRound2(double x) {
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
  // round(x, 2) rounds the exact binary value half-to-even; glibc's %.2f does the same.
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  const double rounded = std::strtod(buf, nullptr);
  // str(float) is the shortest text that reads back exactly, with ".0" for integral values.
  std::string out = fmt::format("{}", rounded);
  if (out.find_first_of(".en") == std::string::npos) out += ".0";
  return out;
}

std::string_view CategoryName(sim::ObjectKind kind) {
  return kind == sim::ObjectKind::kBowl ? "bowl" : "block";
}

std::string ObjectText(const sim::SceneObject& object) {
  const Vec3& p = object.pose.position;
  const auto e = object.pose.Euler();
  return fmt::format("RavenObject(category=\"{}\", color=\"{}\", pose=[{}, {}, {}, {}, {}, {}])",
                     CategoryName(object.kind), object.color, PyRound2(p.x()), PyRound2(p.y()),
                     PyRound2(p.z()), PyRound2(e[0]), PyRound2(e[1]), PyRound2(e[2]));
}

std::string BeliefText(const sim::Scene& scene) {
  std::string out = "RavenBelief({";
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (i > 0) out += ", ";
    out += fmt::format("\"{}\": {}", scene.objects[i].name, ObjectText(scene.objects[i]));
  }
  return out + "})";
}

}  // namespace ifl::blocks
