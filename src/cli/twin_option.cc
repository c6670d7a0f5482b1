#include "cli/twin_option.h"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "sim/ycb_shapes.h"

namespace ifl::cli {

void AddPlanarFlag(CLI::App& command, bool& planar) {
  command.add_flag("--planar", planar, kPlanarHelp);
}

domains::InstanceOptions WithTwin(domains::InstanceOptions options, bool planar) {
  options.embodied = !planar;
  return options;
}

std::string TwinLine(const domains::TaskInfo& info, bool planar) {
  if (info.domain != "drawing") return "";
  return planar ? "Drawing twin: planar (--planar)"
                : "Drawing twin: embodied (UR5e holding the pen)";
}

std::string GeometryLine(const domains::TaskInstance& instance) {
  const sim::Scene* scene = instance.ObservedTabletopScene();
  if (scene == nullptr) return "";
  std::string objects;
  std::vector<sim::ObjectKind> seen;
  for (const sim::SceneObject& o : scene->objects) {
    if (!sim::IsYcb(o.kind) || std::find(seen.begin(), seen.end(), o.kind) != seen.end()) continue;
    seen.push_back(o.kind);
    if (scene->ycb_mesh_dir.empty()) continue;
    const auto shape = sim::LoadYcbShape(scene->ycb_mesh_dir, o.kind);
    if (!shape) continue;
    const sim::DecompositionFidelity& f = (*shape)->fidelity;
    objects += fmt::format("{}{} {} piece{}, volume ratio {:.3f}, uncovered <= {:.1f} mm",
                           objects.empty() ? "" : "; ", sim::ObjectKindName(o.kind), f.pieces,
                           f.pieces == 1 ? "" : "s", f.volume_ratio, 1e3 * f.uncovered_max);
  }
  if (seen.empty()) return "";
  if (scene->ycb_mesh_dir.empty()) return "YCB geometry: primitive compounds";
  return fmt::format("YCB geometry: meshes under {} ({})", scene->ycb_mesh_dir, objects);
}

}  // namespace ifl::cli
