// Arrange-YCB with --ycb-dir: the objects' geometry from meshes everywhere (scene generation,
// twin, program API, grasp sampler, goal checks), on the generated stand-ins for the
// google_16k meshes and, where IFL_YCB_DIR names a YCB folder, on the real meshes too.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <ctime>
#include <map>
#include <numbers>

#include "domains/task_catalog.h"
#include "domains/task_registry.h"
#include "domains/ycb/grasp_sampler.h"
#include "domains/ycb/program_api.h"
#include "domains/ycb/ycb_goal_checks.h"
#include "domains/ycb/ycb_scenes.h"
#include "sim/twin.h"
#include "sim/ycb_shapes.h"
#include "ycb_standin_meshes.h"

namespace ifl::ycb {
namespace {

using sim::ObjectKind;
using ::testing::HasSubstr;

sim::WorldState YcbMeshStateOf(const sim::Scene& s) {
  sim::WorldState st;
  for (const auto& o : s.objects) st.objects.push_back({o.name, o.pose});
  return st;
}

class YcbMeshDatasetTest : public ::testing::TestWithParam<std::string> {};

// Scenes rest at the meshes' heights without contacts, and the API tells the mesh sizes.
TEST_P(YcbMeshDatasetTest, ScenesAndProgramApiUseTheMeshGeometry) {
  const std::string& dir = GetParam();
  for (const char* task : {"ycb-packing", "ycb-stacking"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(fmt::format("{} seed {}", task, seed));
      auto inst = domains::MakeInstance(task, seed, {.ycb_mesh_dir = dir});
      ASSERT_TRUE(inst) << inst.error().ToString();
      const sim::Scene& scene = *(*inst)->ObservedTabletopScene();
      EXPECT_EQ(scene.ycb_mesh_dir, dir);
      const Json api = (*inst)->MakeProgramApi().initial_state;
      for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const sim::SceneObject& o = scene.objects[i];
        const auto shape = sim::YcbShapeOf(scene, o.kind);
        ASSERT_TRUE(shape->from_mesh());
        EXPECT_NEAR(shape->LowestPoint(o.pose), 0.0, 1e-9) << o.name;
        EXPECT_NEAR(o.pose.position.z(), shape->com_height, 1e-12);
        const Json& a = api["objects"][i];
        EXPECT_NEAR(a["extent"][0].get<double>(), shape->extents.x(), 1e-12);
        EXPECT_NEAR(a["extent"][2].get<double>(), shape->extents.z(), 1e-12);
        EXPECT_NEAR(a["bottom_offset"].get<double>(), shape->com_height, 1e-12);
        EXPECT_NEAR(a["top_offset"].get<double>(), shape->bounds_max.z(), 1e-12);
      }
      // At rest where spawned, touching only the table.
      auto settled = sim::SettleState(scene, YcbMeshStateOf(scene), YcbTwinOptions());
      ASSERT_TRUE(settled) << settled.error().message;
      for (const auto& [a, b] : settled->contacts) {
        EXPECT_TRUE(a == "table" || b == "table") << a << " touches " << b;
      }
      for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        EXPECT_LT((settled->state.objects[i].pose.position - scene.objects[i].pose.position).norm(),
                  0.002)
            << scene.objects[i].name;
      }
      // The scene JSON names the geometry source.
      EXPECT_EQ((*inst)->SceneJson().value("ycb_mesh_dir", std::string()), dir);
    }
  }
}

// Every object of the stacking scenes has holding grasps on its mesh, each confirmed by a pick
// in a separate twin; and a draw costs well under a millisecond (printed, not asserted).
TEST_P(YcbMeshDatasetTest, GraspDrawsHoldOnTheMeshes) {
  const std::string& dir = GetParam();
  const domains::Task* task = domains::FindTask("ycb-stacking");
  ASSERT_NE(task, nullptr);
  int holds = 0, failed = 0;
  double seconds = 0.0;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    auto scene = task->SceneForSeed(seed, dir);
    ASSERT_TRUE(scene) << scene.error().ToString();
    auto model = sim::TwinModel::Build(*scene, task->twin_options);
    ASSERT_TRUE(model) << model.error().ToString();
    GraspSampler sampler(*model);
    sim::Twin check(*model);
    for (const sim::SceneObject& o : scene->objects) {
      const auto shape = sim::YcbShapeOf(*scene, o.kind);
      for (std::uint64_t draw = 0; draw < 8; ++draw) {
        Rng rng = Rng::Derive({seed, draw, 0x6d65});
        const std::clock_t t0 = std::clock();
        auto g = sampler.Sample(o.name, rng);
        seconds += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
        if (!g) {
          ++failed;
          continue;
        }
        EXPECT_GE(g->position.x(), shape->bounds_min.x());
        EXPECT_LE(g->position.y(), shape->bounds_max.y());
        check.Reset();
        EXPECT_EQ(check.AnalyzeGrasp(o.name, *g).outcome, sim::GraspAnalysis::Outcome::kHolds);
        const auto v = check.Step(Action{"pick", {o.name, *g}}, 0);
        EXPECT_TRUE(v.empty()) << o.name << ": " << (v.empty() ? "" : v[0].message);
        EXPECT_EQ(check.State().held, o.name);
        ++holds;
      }
    }
  }
  std::printf("%s: %d holding grasps, %d draws without one, %.3f ms CPU per draw\n", dir.c_str(),
              holds, failed, 1e3 * seconds / (holds + failed));
  EXPECT_LE(failed, 1);
}

// The grasp sampler's quick test (cheapest checks first, stop at the first rejection) accepts
// exactly the grasps the full analysis says hold without reaching past a pad: every outcome
// on uniform grasps over each object's footprint, on the meshes and on the primitives.
void ExpectQuickGraspTestAgrees(const std::string& dir) {
  const domains::Task* task = domains::FindTask("ycb-stacking");
  ASSERT_NE(task, nullptr);
  auto scene = task->SceneForSeed(1, dir);
  ASSERT_TRUE(scene) << scene.error().ToString();
  auto model = sim::TwinModel::Build(*scene, task->twin_options);
  ASSERT_TRUE(model) << model.error().ToString();
  sim::Twin twin(*model);
  std::map<sim::GraspAnalysis::Outcome, int> outcomes;
  int holding = 0;
  for (const sim::SceneObject& o : scene->objects) {
    const auto shape = sim::YcbShapeOf(*scene, o.kind);
    Rng rng = Rng::Derive({7, static_cast<std::uint64_t>(o.kind), 0x7175});
    for (int i = 0; i < 300; ++i) {
      const Pose g = MakeGrasp(rng.Uniform(shape->bounds_min.x(), shape->bounds_max.x()),
                               rng.Uniform(shape->bounds_min.y(), shape->bounds_max.y()),
                               rng.Uniform(-std::numbers::pi, std::numbers::pi));
      const sim::GraspAnalysis a = twin.AnalyzeGrasp(o.name, g);
      const bool holds = a.outcome == sim::GraspAnalysis::Outcome::kHolds && !a.reaches_past_pad;
      ++outcomes[a.outcome];
      holding += holds;
      ASSERT_EQ(twin.GraspHolds(o.name, g), holds)
          << o.name << " grasp " << i << ": outcome " << static_cast<int>(a.outcome);
    }
  }
  // The draws cover every rejection and plenty of holding grasps.
  EXPECT_GE(holding, 100);
  for (auto k :
       {sim::GraspAnalysis::Outcome::kNothingBetween, sim::GraspAnalysis::Outcome::kTooWide,
        sim::GraspAnalysis::Outcome::kOtherObject, sim::GraspAnalysis::Outcome::kUnstable}) {
    EXPECT_GT(outcomes[k], 0) << "outcome " << static_cast<int>(k) << " never drawn";
  }
}
TEST_P(YcbMeshDatasetTest, QuickGraspTestAgreesWithTheFullAnalysis) {
  ExpectQuickGraspTestAgrees(GetParam());
}
TEST(YcbMeshTest, QuickGraspTestAgreesWithTheFullAnalysisOnPrimitives) {
  ExpectQuickGraspTestAgrees("");
}

// The goal checks judge the meshes: an object resting on another at the meshes' heights.
TEST_P(YcbMeshDatasetTest, StackingGoalCheckSettlesTheMeshes) {
  const std::string& dir = GetParam();
  auto can = sim::LoadYcbShape(dir, ObjectKind::kPottedMeatCan);
  auto apple = sim::LoadYcbShape(dir, ObjectKind::kApple);
  ASSERT_TRUE(can && apple);
  sim::Scene s;
  s.ycb_mesh_dir = dir;
  s.objects.push_back(
      MakeYcbObject(0, {ObjectKind::kPottedMeatCan, "blue"}, 0.1, -0.5, 0.0, can->get()));
  s.objects.push_back(MakeYcbObject(1, {ObjectKind::kApple, "red"}, -0.1, -0.5, 0.0, apple->get()));
  EXPECT_FALSE(CheckStackingYcb(s, YcbMeshStateOf(s)).met);
  sim::WorldState on = YcbMeshStateOf(s);
  on.objects[1].pose =
      Pose::FromXyzRpy(0.1, -0.5, (*can)->extents.z() + (*apple)->com_height + 0.001, 0, 0, 0);
  const auto r = CheckStackingYcb(s, on);
  EXPECT_TRUE(r.met) << r.reason;
  EXPECT_THAT(r.reason, HasSubstr("object_1 (apple) rests on object_0 (potted_meat_can)"));
  // The record names the geometry.
  const Json rec = sim::YcbGeometryRecord(s);
  EXPECT_EQ(rec["source"], "meshes");
  EXPECT_EQ(rec["objects"]["apple"]["sha256"].get<std::string>().size(), 64u);
  EXPECT_GT(rec["objects"]["apple"]["fidelity"]["volume_ratio"].get<double>(), 0.9);
  s.ycb_mesh_dir.clear();
  EXPECT_EQ(sim::YcbGeometryRecord(s)["source"], "primitives");
}

INSTANTIATE_TEST_SUITE_P(Datasets, YcbMeshDatasetTest,
                         ::testing::ValuesIn(ycb_standin::MeshDatasetsForTests()),
                         [](const auto& param_info) {
                           return param_info.index == 0 ? "standins" : "real";
                         });

TEST(YcbMeshTest, AMissingMeshIsAnErrorNamingTheFile) {
  auto inst = domains::MakeInstance("ycb-packing", 1, {.ycb_mesh_dir = "/nonexistent/ycb"});
  ASSERT_FALSE(inst);
  EXPECT_THAT(inst.error().ToString(), HasSubstr("011_banana/google_16k/nontextured.ply"));
}

}  // namespace
}  // namespace ifl::ycb
