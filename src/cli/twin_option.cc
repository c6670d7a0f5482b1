#include "cli/twin_option.h"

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

}  // namespace ifl::cli
