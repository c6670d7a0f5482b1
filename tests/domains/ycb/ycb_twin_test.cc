// The object-named YCB skills in the twin: every violation kind from a constructed case,
// feasible hand-written plans, the grasp sampler, re-picking a moved object, real meshes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "domains/task_registry.h"
#include "domains/ycb/grasp_sampler.h"
#include "domains/ycb/ycb_goal_checks.h"
#include "domains/ycb/ycb_scenes.h"
#include "sim/twin.h"
#include "sim/ycb_objects.h"

namespace ifl::ycb {
namespace {

using sim::ObjectKind;
using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

std::shared_ptr<const sim::TwinModel> Build(const sim::Scene& scene,
                                            sim::TwinOptions opt = YcbTwinOptions()) {
  auto m = sim::TwinModel::Build(scene, opt);
  EXPECT_TRUE(m.has_value()) << (m ? "" : m.error().message);
  return *m;
}

sim::Scene One(ObjectKind kind, double x = 0.0, double y = -0.5, double yaw = 0.0) {
  sim::Scene s;
  s.objects.push_back(MakeYcbObject(0, {kind, "red"}, x, y, yaw));
  return s;
}

Action Pick(const std::string& o, const Pose& g) { return Action{"pick", {o, g}}; }
Action Place(const std::string& o, const Pose& g, const Pose& p) {
  return Action{"place", {o, g, p}};
}
// Resting pose of `kind` at (x, y) with yaw.
Pose Rest(ObjectKind kind, double x, double y, double yaw = 0.0) {
  return Pose::FromXyzRpy(x, y, sim::YcbInfo(kind).com_height, 0, 0, yaw);
}

std::string Messages(const std::vector<Violation>& v) {
  std::string s;
  for (const auto& x : v) s += x.message + "; ";
  return s;
}

TEST(YcbTwinTest, CentredGraspHoldsAndPlaceIsFeasible) {
  auto model = Build(One(ObjectKind::kApple));
  sim::Twin twin(model);
  // Pads across y of the apple (grasp yaw 0 closes along the object's y... any yaw works).
  const Pose g = MakeGrasp(0, 0, 0);
  auto v = twin.Step(Pick("object_0", g), 0);
  EXPECT_TRUE(v.empty()) << Messages(v);
  ASSERT_TRUE(twin.State().held);
  // Held 0.15 above the table at hover.
  EXPECT_NEAR(twin.State().objects[0].pose.position.z(), sim::YcbInfo(ObjectKind::kApple).com_height + 0.15,
              1e-3);
  v = twin.Step(Place("object_0", g, Rest(ObjectKind::kApple, 0.1, -0.6)), 1);
  EXPECT_TRUE(v.empty()) << Messages(v);
  const auto s = twin.State();
  EXPECT_FALSE(s.held);
  EXPECT_NEAR(s.objects[0].pose.position.x(), 0.1, 5e-3);
  EXPECT_NEAR(s.objects[0].pose.position.y(), -0.6, 5e-3);
  EXPECT_NEAR(s.objects[0].pose.position.z(), sim::YcbInfo(ObjectKind::kApple).com_height, 2e-3);
}

}  // namespace
}  // namespace ifl::ycb
