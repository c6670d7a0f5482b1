#include "domains/drawing/embodied_drawing_twin.h"

#include <fmt/format.h>

#include <cmath>

namespace ifl::drawing {

EmbodiedDrawingTwin::EmbodiedDrawingTwin(TurtleState initial, EmbodiedOptions options)
    : planar_(std::move(initial)), options_(options) {}

void EmbodiedDrawingTwin::Reset() {
  planar_.Reset();
  joints_ = sim::kHomeJoints;
}

std::vector<Violation> EmbodiedDrawingTwin::Step(const Action& action, int index) {
  std::vector<Violation> out;
  const auto line = ParseDrawLine(action);
  if (line && InsideCanvas(line->a) && InsideCanvas(line->b)) {
    // tries one tool-tip target; on failure reports it and keeps the arm where it was
    auto reach = [&](Point p, double z, const std::string& what) {
      const Pose target = PenPoseAt(p, z, options_.origin_x, options_.origin_y);
      if (auto q = sim::InverseKinematics(target, joints_)) {
        joints_ = *q;
        return true;
      }
      const Vec3 t = target.position;
      out.push_back(Violation{
          ViolationKind::kIkFailure,
          fmt::format("IK Failure: {} ({}, {}) at table ({:.3f}, {:.3f}, {:.3f}) is out of reach "
                      "of the UR5e holding the pen",
                      what, PythonRound2(p.x), PythonRound2(p.y), t.x(), t.y(), t.z()),
          {what},
          {{"x", p.x}, {"y", p.y}, {"table_x", t.x()}, {"table_y", t.y()}, {"table_z", t.z()}}});
      return false;
    };
    const double hover_z = options_.tip_z + options_.hover_height;
    reach(line->a, hover_z, "hover above the line start");
    reach(line->a, options_.tip_z, "line start");
    const double length_m = Length(*line) * kMetresPerUnit;
    if (options_.waypoint_spacing > 0.0 && length_m > options_.waypoint_spacing) {
      const int pieces = static_cast<int>(std::ceil(length_m / options_.waypoint_spacing));
      for (int i = 1; i < pieces; ++i) {
        const double f = static_cast<double>(i) / pieces;
        // report only the first unreachable waypoint of a line
        if (!reach(line->a + f * (line->b - line->a), options_.tip_z, "waypoint on the line")) {
          break;
        }
      }
    }
    reach(line->b, options_.tip_z, "line end");
    reach(line->b, hover_z, "hover above the line end");
  }
  std::vector<Violation> planar = planar_.Step(action, index);
  out.insert(out.end(), std::make_move_iterator(planar.begin()),
             std::make_move_iterator(planar.end()));
  return out;
}

}  // namespace ifl::drawing
