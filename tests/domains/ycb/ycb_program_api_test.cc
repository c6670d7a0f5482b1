// The YCB side of model-written programs: the program API descriptor (ycb/api.py and the
// initial state with object sizes), the tabletop instance choosing the API and simulator per
// domain, and the grasp source CCSP draws GraspSampler(object) values from.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "domains/blocks/program_api.h"
#include "domains/task_catalog.h"
#include "domains/task_registry.h"
#include "domains/ycb/program_api.h"
#include "domains/ycb/ycb_simulator.h"
#include "sim/twin.h"
#include "sim/ycb_objects.h"

namespace ifl::ycb {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::shared_ptr<const sim::TwinModel> ModelFor(const domains::Task& task, const sim::Scene& scene) {
  auto m = sim::TwinModel::Build(scene, task.twin_options);
  EXPECT_TRUE(m.has_value()) << m.error().ToString();
  return m.value_or(nullptr);
}

TEST(YcbProgramApiTest, InitialStateCarriesPosesAndSizesOfEveryObject) {
  const domains::Task* task = domains::FindTask("ycb-stacking");
  ASSERT_NE(task, nullptr);
  auto scene = task->SceneForSeed(4);
  ASSERT_TRUE(scene);
  const domains::ProgramApi api = MakeProgramApi(*scene);
  EXPECT_EQ(api.domain, "ycb");
  EXPECT_THAT(api.python_source, HasSubstr("class RavenGrasp(RavenPose)"));
  EXPECT_THAT(api.python_source, HasSubstr("class GraspSampler(Sampler)"));
  EXPECT_THAT(api.python_source, HasSubstr("class ContinuousSampler"));
  EXPECT_THAT(api.python_source, Not(HasSubstr("BLOCK_SIZE")));
  const Json& objects = api.initial_state["objects"];
  ASSERT_EQ(objects.size(), scene->objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const sim::SceneObject& o = scene->objects[i];
    const sim::YcbObjectInfo& info = sim::YcbInfo(o.kind);
    EXPECT_EQ(objects[i]["name"], o.name);
    EXPECT_EQ(objects[i]["category"], info.category);
    EXPECT_DOUBLE_EQ(objects[i]["pose"][0].get<double>(), o.pose.position.x());
    EXPECT_DOUBLE_EQ(objects[i]["pose"][2].get<double>(), o.pose.position.z());
    // A resting object's frame is bottom_offset above the table.
    EXPECT_NEAR(objects[i]["bottom_offset"].get<double>(), o.pose.position.z(), 1e-6);
    EXPECT_NEAR(objects[i]["bottom_offset"].get<double>() + objects[i]["top_offset"].get<double>(),
                info.extents.z(), 2e-3);
    EXPECT_NEAR(objects[i]["extent"][1].get<double>(), info.extents.y(), 2e-3);
  }
}

TEST(YcbProgramApiTest, InstancesServeTheirDomainsApiAndSimulator) {
  auto ycb = domains::MakeInstance("ycb-packing", 1);
  ASSERT_TRUE(ycb.has_value()) << ycb.error().ToString();
  EXPECT_EQ((*ycb)->MakeProgramApi().domain, "ycb");
  auto sim = (*ycb)->MakeSimulator();
  ASSERT_NE(sim->grasp_source(), nullptr);

  auto blocks = domains::MakeInstance("packing", 1);
  ASSERT_TRUE(blocks.has_value());
  EXPECT_EQ((*blocks)->MakeSimulator()->grasp_source(), nullptr);
  // The blocks API is exactly what it was: prelude + blocks/api.py of the scene.
  const domains::Task* packing = domains::FindTask("packing");
  auto scene = packing->SceneForSeed(1);
  ASSERT_TRUE(scene);
  const domains::ProgramApi api = (*blocks)->MakeProgramApi();
  const domains::ProgramApi direct = blocks::MakeProgramApi(*scene);
  EXPECT_EQ(api.domain, "blocks");
  EXPECT_EQ(api.python_source, direct.python_source);
  EXPECT_EQ(api.initial_state, direct.initial_state);
}

TEST(YcbProgramApiTest, ObservationNoiseMovesTheApiStateNotTheGraspSource) {
  auto inst = domains::MakeInstance("ycb-stacking", 2);
  ASSERT_TRUE(inst.has_value());
  Rng noise(3);
  auto noisy = (*inst)->WithObservationNoise(0.01, noise);
  EXPECT_NE(noisy->MakeProgramApi().initial_state, (*inst)->MakeProgramApi().initial_state);
  // Grasps are judged in the true scene: the same draw from both instances.
  auto a = (*inst)->MakeSimulator();
  auto b = noisy->MakeSimulator();
  Rng ra(9), rb(9);
  auto ga = a->grasp_source()->SampleGrasp("object_2", ra);
  auto gb = b->grasp_source()->SampleGrasp("object_2", rb);
  ASSERT_TRUE(ga && gb);
  EXPECT_EQ(*ga, *gb);
}

// Over many seeds and every object of several scenes, a draw is a top-down grasp inside the
// object's footprint that the grasp test says holds, and the pick run on a separate twin
// holds the object; or the draw fails and says why.
TEST(YcbGraspSourceTest, DrawsHoldOrReportInfeasibleGraspOverManySeeds) {
  int holds = 0, failed = 0;
  std::string failures;
  for (const char* name : {"ycb-packing", "ycb-stacking"}) {
    const domains::Task* task = domains::FindTask(name);
    ASSERT_NE(task, nullptr);
    for (std::uint64_t scene_seed = 1; scene_seed <= 3; ++scene_seed) {
      auto scene = task->SceneForSeed(scene_seed);
      ASSERT_TRUE(scene);
      auto model = ModelFor(*task, *scene);
      ASSERT_NE(model, nullptr);
      YcbSimulator simulator(model);
      sim::Twin check(model);
      for (const sim::SceneObject& o : scene->objects) {
        const sim::YcbObjectInfo& info = sim::YcbInfo(o.kind);
        for (std::uint64_t draw = 0; draw < 12; ++draw) {
          Rng rng = Rng::Derive({scene_seed, draw, 0x7465});
          auto g = simulator.SampleGrasp(o.name, rng);
          if (!g) {
            EXPECT_THAT(g.error().message, HasSubstr("no holding top-down grasp of " + o.name));
            ++failed;
            failures += fmt::format(" {} seed {} draw {};", o.name, scene_seed, draw);
            // Only the power drill lying on its side is this hard to hold with the pads
            // 11-52 mm above the tip (docs/twin.md): 400 draws can miss its few grasps.
            EXPECT_EQ(o.kind, sim::ObjectKind::kPowerDrill) << failures;
            continue;
          }
          EXPECT_NEAR(g->position.z(), 0.005, 1e-12);
          EXPECT_NEAR((g->orientation * Vec3::UnitZ()).z(), -1.0, 1e-9);
          EXPECT_GE(g->position.x(), info.bounds_min.x());
          EXPECT_LE(g->position.x(), info.bounds_max.x());
          EXPECT_GE(g->position.y(), info.bounds_min.y());
          EXPECT_LE(g->position.y(), info.bounds_max.y());
          check.Reset();
          const sim::GraspAnalysis a = check.AnalyzeGrasp(o.name, *g);
          EXPECT_EQ(a.outcome, sim::GraspAnalysis::Outcome::kHolds) << o.name;
          EXPECT_LE(a.width, 0.085);
          EXPECT_LE(a.load, 1.0);
          const auto v = check.Step(Action{"pick", {o.name, *g}}, 0);
          EXPECT_TRUE(v.empty()) << o.name << ": " << (v.empty() ? "" : v[0].message);
          EXPECT_EQ(check.State().held, o.name);
          ++holds;
        }
      }
    }
  }
  EXPECT_EQ(holds + failed, (3 + 6) * 3 * 12);
  EXPECT_LE(failed, 1) << "every object of these scenes has a holding grasp:" << failures;
}

TEST(YcbGraspSourceTest, ADrawIsAFunctionOfItsRngAlone) {
  const domains::Task* task = domains::FindTask("ycb-stacking");
  auto scene = task->SceneForSeed(1);
  ASSERT_TRUE(scene);
  auto model = ModelFor(*task, *scene);
  YcbSimulator simulator(model);
  Rng r1(42);
  auto first = simulator.SampleGrasp("object_3", r1);
  ASSERT_TRUE(first);
  // Other draws and a half-run plan in between change nothing.
  Rng other(7);
  ASSERT_TRUE(simulator.SampleGrasp("object_1", other));
  simulator.Reset();
  EXPECT_TRUE(simulator.Step(Action{"pick", {std::string("object_3"), *first}}, 0).empty());
  Rng r2(42);
  auto again = simulator.SampleGrasp("object_3", r2);
  ASSERT_TRUE(again);
  EXPECT_EQ(*first, *again);
  // And the simulator's own state was not touched by the draw: object_3 is still held.
  EXPECT_EQ(simulator.twin().State().held, "object_3");
}

TEST(YcbGraspSourceTest, UnknownObjectIsAnError) {
  const domains::Task* task = domains::FindTask("ycb-packing");
  auto scene = task->SceneForSeed(1);
  ASSERT_TRUE(scene);
  YcbSimulator simulator(ModelFor(*task, *scene));
  Rng rng(1);
  auto g = simulator.SampleGrasp("object_7", rng);
  ASSERT_FALSE(g);
  EXPECT_THAT(g.error().message, HasSubstr("no object 'object_7'"));
}

}  // namespace
}  // namespace ifl::ycb
