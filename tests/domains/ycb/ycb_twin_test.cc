// The object-named YCB skills in the twin: every violation kind from a constructed case,
// feasible hand-written plans, the grasp sampler, re-picking a moved object, real meshes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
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

std::string YcbTwinMessages(const std::vector<Violation>& v) {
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
  EXPECT_TRUE(v.empty()) << YcbTwinMessages(v);
  ASSERT_TRUE(twin.State().held);
  // Held 0.15 above the table at hover.
  EXPECT_NEAR(twin.State().objects[0].pose.position.z(),
              sim::YcbInfo(ObjectKind::kApple).com_height + 0.15, 1e-3);
  v = twin.Step(Place("object_0", g, Rest(ObjectKind::kApple, 0.1, -0.6)), 1);
  EXPECT_TRUE(v.empty()) << YcbTwinMessages(v);
  const auto s = twin.State();
  EXPECT_FALSE(s.held);
  EXPECT_NEAR(s.objects[0].pose.position.x(), 0.1, 5e-3);
  EXPECT_NEAR(s.objects[0].pose.position.y(), -0.6, 5e-3);
  EXPECT_NEAR(s.objects[0].pose.position.z(), sim::YcbInfo(ObjectKind::kApple).com_height, 2e-3);
}

TEST(YcbTwinTest, PadLandingOnANeighbourIsACollision) {
  sim::Scene s = One(ObjectKind::kApple);
  // Grasp yaw pi/2 closes along world y (the pads sit along the tip's x axis): the +y pad
  // (inner face at y + 0.041) lands on the strawberry.
  s.objects.push_back(MakeYcbObject(1, {ObjectKind::kStrawberry, "red"}, 0.0, -0.5 + 0.062, 0));
  auto model = Build(s);
  sim::Twin twin(model);
  const auto v = twin.Step(Pick("object_0", MakeGrasp(0, 0, kPi / 2)), 0);
  ASSERT_EQ(v.size(), 1u) << YcbTwinMessages(v);
  EXPECT_EQ(v[0].kind, ViolationKind::kCollision);
  EXPECT_EQ(v[0].message, "[Twin] Collision detected between object_1 object gripper finger");
  EXPECT_FALSE(twin.State().held);
}

TEST(YcbTwinTest, NothingBetweenThePadsIsAnInfeasibleGrasp) {
  auto model = Build(One(ObjectKind::kApple));
  sim::Twin twin(model);
  const auto v = twin.Step(Pick("object_0", MakeGrasp(0.06, 0, kPi / 2)), 0);
  ASSERT_EQ(v.size(), 1u) << YcbTwinMessages(v);
  EXPECT_EQ(v[0].kind, ViolationKind::kInfeasibleGrasp);
  EXPECT_EQ(v[0].message, "Infeasible grasp");
  EXPECT_THAT(v[0].entities, ::testing::ElementsAre("object_0", "nothing between the pads"));
  EXPECT_FALSE(twin.State().held);
}

TEST(YcbTwinTest, WiderThanTheStrokeIsAnInfeasibleGraspNotACollision) {
  auto model = Build(One(ObjectKind::kPottedMeatCan));
  sim::Twin twin(model);
  // Closing across the can's 0.060 side (along world y, grasp yaw pi/2) holds it ...
  auto v = twin.Step(Pick("object_0", MakeGrasp(0, 0, kPi / 2)), 0);
  EXPECT_TRUE(v.empty()) << YcbTwinMessages(v);
  EXPECT_EQ(twin.State().held, "object_0");
  twin.Reset();
  // ... across its 0.102 side the pads land on it.
  v = twin.Step(Pick("object_0", MakeGrasp(0, 0, 0)), 0);
  ASSERT_EQ(v.size(), 1u) << YcbTwinMessages(v);
  EXPECT_EQ(v[0].kind, ViolationKind::kInfeasibleGrasp);
  EXPECT_EQ(v[0].entities[1], "wider than the stroke");
  EXPECT_NEAR(v[0].values.at("width"), 0.1021, 1e-3);
  EXPECT_DOUBLE_EQ(v[0].values.at("stroke"), 0.085);
}

TEST(YcbTwinTest, AnotherObjectBetweenThePadsIsAnInfeasibleGrasp) {
  // Pads close along world x (grasp yaw 0), inner faces at x = +-0.041 around the tip at x = 0;
  // the pad rows span y +-0.008, the pads y +-0.013. The banana's middle segment spans x in
  // [-0.039, -0.003]; the strawberry sits 2.5 cm off in +y, so within the pads' band it spans
  // x up to 0.0399 and its widest section (x from -0.0024) lies beside the banana, not on it.
  sim::Scene s;
  s.objects.push_back(
      MakeYcbObject(0, {ObjectKind::kBanana, "yellow"}, -0.0059, -0.5 + 0.01145, 0));
  s.objects.push_back(
      MakeYcbObject(1, {ObjectKind::kStrawberry, "red"}, 0.0205 - 0.0006, -0.475 - 0.00035, 0));
  auto model = Build(s);
  sim::Twin twin(model);
  const auto v = twin.Step(Pick("object_0", MakeGrasp(0.0059, -0.01145, 0)), 0);
  ASSERT_EQ(v.size(), 1u) << YcbTwinMessages(v);
  EXPECT_EQ(v[0].kind, ViolationKind::kInfeasibleGrasp);
  EXPECT_THAT(v[0].entities,
              ::testing::ElementsAre("object_0", "another object between the pads", "object_1"));
}

TEST(YcbTwinTest, DrillHeldFarFromItsCentroidIsAnUnstableGrasp) {
  auto model = Build(One(ObjectKind::kPowerDrill));
  sim::Twin twin(model);
  // Across the barrel (0.055 wide) 2 cm from the centroid: holds.
  auto a = twin.AnalyzeGrasp("object_0", MakeGrasp(-0.02, 0.0524, kPi / 2));
  EXPECT_EQ(a.outcome, sim::GraspAnalysis::Outcome::kHolds);
  EXPECT_NEAR(a.width, 0.055, 1e-3);
  auto v = twin.Step(Pick("object_0", MakeGrasp(-0.02, 0.0524, kPi / 2)), 0);
  EXPECT_TRUE(v.empty()) << YcbTwinMessages(v);
  twin.Reset();
  // At the barrel's end, 9 cm out: the 0.895 kg drill would turn in the pads.
  v = twin.Step(Pick("object_0", MakeGrasp(-0.09, 0.0524, kPi / 2)), 0);
  ASSERT_EQ(v.size(), 1u) << YcbTwinMessages(v);
  EXPECT_EQ(v[0].kind, ViolationKind::kUnstableGrasp);
  EXPECT_EQ(v[0].message, "Unstable grasp");
  EXPECT_GT(v[0].values.at("load"), 1.0);
  EXPECT_NEAR(v[0].values.at("com_offset"), 0.09, 2e-3);
  EXPECT_FALSE(twin.State().held);
  // A similar arm on the 66 g banana is fine: the test scales with the mass.
  auto banana = Build(One(ObjectKind::kBanana));
  sim::Twin t2(banana);
  // Across the -y end segment, 5.4 cm from the centroid's line.
  a = t2.AnalyzeGrasp("object_0", MakeGrasp(0.0265, -0.064, 1.0736));
  EXPECT_EQ(a.outcome, sim::GraspAnalysis::Outcome::kHolds) << a.load;
}

TEST(YcbTwinTest, DroppingFromHighIsAnUnstablePlacement) {
  auto model = Build(One(ObjectKind::kApple));
  sim::Twin twin(model);
  const Pose g = MakeGrasp(0, 0, 0);
  ASSERT_TRUE(twin.Step(Pick("object_0", g), 0).empty());
  Pose high = Rest(ObjectKind::kApple, 0.05, -0.45);
  high.position.z() += 0.2;
  const auto v = twin.Step(Place("object_0", g, high), 1);
  ASSERT_EQ(v.size(), 1u) << YcbTwinMessages(v);
  EXPECT_EQ(v[0].kind, ViolationKind::kUnstablePlacement);
  EXPECT_EQ(v[0].message, "Unstable placement");
  EXPECT_GT(v[0].values.at("drift"), 0.2);
  EXPECT_DOUBLE_EQ(v[0].values.at("threshold"), 0.1);
}

TEST(YcbTwinTest, BoundsNotHoldingIkAndArguments) {
  auto model = Build(One(ObjectKind::kApple));
  sim::Twin twin(model);
  const Pose g = MakeGrasp(0, 0, 0);
  auto v = twin.Step(Place("object_0", g, Rest(ObjectKind::kApple, 0, -0.5)), 0);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::kNotHolding);
  EXPECT_EQ(v[0].message, "Tried to place while not holding an object");

  ASSERT_TRUE(twin.Step(Pick("object_0", g), 1).empty());
  v = twin.Step(Place("object_0", g, Rest(ObjectKind::kApple, 0.35, -0.5)), 2);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::kOutOfBounds);
  EXPECT_EQ(v[0].message, "x > TABLE_BOUNDS");
  v = twin.Step(Place("object_0", g, Rest(ObjectKind::kApple, 0.0, -0.85)), 3);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].message, "y < TABLE_BOUNDS");
  Pose unreachable = Rest(ObjectKind::kApple, 0.0, -0.5);
  unreachable.position.z() = 1.5;
  v = twin.Step(Place("object_0", g, unreachable), 4);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::kIkFailure);

  v = twin.Step(Action{"pick", {std::string("object_0")}}, 5);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::kBadArguments);
  EXPECT_THAT(v[0].message, HasSubstr("[object_name, grasp]"));
  v = twin.Step(Pick("object_9", g), 6);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::kBadArguments);
  EXPECT_THAT(v[0].message, HasSubstr("unknown object 'object_9'"));
  v = twin.Step(Action{"push", {std::string("object_0"), g}}, 7);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::kUnknownAction);
  // Picking while holding something.
  v = twin.Step(Pick("object_0", g), 8);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_THAT(v[0].message, HasSubstr("while holding object_0"));
}

TEST(YcbTwinTest, RepickUsesTheCurrentPoseNotTheInitialOne) {
  auto model = Build(One(ObjectKind::kStrawberry));
  sim::Twin twin(model);
  const Pose g = MakeGrasp(0, 0, 0.3);
  ASSERT_TRUE(twin.Step(Pick("object_0", g), 0).empty());
  ASSERT_TRUE(
      twin.Step(Place("object_0", g, Rest(ObjectKind::kStrawberry, 0.15, -0.35)), 1).empty());
  // PRoC3S would target the initial pose (0, -0.5) and close on nothing.
  auto v = twin.Step(Pick("object_0", g), 2);
  EXPECT_TRUE(v.empty()) << YcbTwinMessages(v);
  ASSERT_EQ(twin.State().held, "object_0");
  ASSERT_TRUE(
      twin.Step(Place("object_0", g, Rest(ObjectKind::kStrawberry, -0.1, -0.6)), 3).empty());
  EXPECT_NEAR(twin.State().objects[0].pose.position.x(), -0.1, 5e-3);
  EXPECT_NEAR(twin.State().objects[0].pose.position.y(), -0.6, 5e-3);
}

TEST(YcbTwinTest, SampledGraspsHoldWhatTheyGrasp) {
  const auto* task = domains::FindTask("ycb-stacking");
  ASSERT_NE(task, nullptr);
  int holds = 0, protocol_holds = 0, protocol_draws = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    auto scene = task->SceneForSeed(seed);
    ASSERT_TRUE(scene);
    auto model = Build(*scene, task->twin_options);
    GraspSampler sampler(model);
    sim::Twin twin(model);
    Rng rng(seed);
    for (const auto& o : scene->objects) {
      auto g = sampler.Sample(o.name, rng);
      ASSERT_TRUE(g) << o.name << ": " << g.error().message;
      twin.Reset();
      const auto v = twin.Step(Pick(o.name, *g), 0);
      EXPECT_TRUE(v.empty()) << o.name << ": " << YcbTwinMessages(v);
      ASSERT_EQ(twin.State().held, o.name);
      // The held object rose with the hand: 0.15 above where it was.
      const sim::WorldState held = twin.State();  // (State() returns a copy: keep it alive)
      const auto* s = held.Find(o.name);
      EXPECT_NEAR(s->pose.position.z(), o.pose.position.z() + 0.15, 1e-6);
      ++holds;
      // The protocol's sampler (x, y ~ U(-0.04, 0.04) around the centroid) for comparison.
      for (int k = 0; k < 20; ++k) {
        const Pose pg =
            MakeGrasp(rng.Uniform(-0.04, 0.04), rng.Uniform(-0.04, 0.04), rng.Uniform(-kPi, kPi));
        twin.Reset();
        const auto pv = twin.Step(Pick(o.name, pg), 0);
        protocol_holds += pv.empty() && twin.State().held == o.name;
        ++protocol_draws;
      }
    }
  }
  EXPECT_EQ(holds, 18);
  // Not a claim about the protocol sampler's rate, just that it is not trivially 100 %.
  EXPECT_LT(protocol_holds, protocol_draws);
  std::printf("protocol-style grasps that hold: %d of %d\n", protocol_holds, protocol_draws);
}

// --ycb-dir: a box-shaped stand-in mesh written as PLY in the YCB layout, with its long
// sides cut into 8 segments along y (a real scan is dense, so slabs get their own triangles).
void WritePlyBox(const std::filesystem::path& file, const Vec3& lo, const Vec3& hi, bool binary) {
  std::filesystem::create_directories(file.parent_path());
  constexpr int kSeg = 8;
  std::vector<Vec3> v;
  for (int k = 0; k <= kSeg; ++k) {
    const double y = lo.y() + (hi.y() - lo.y()) * k / kSeg;
    // Ring k: (lo.x, lo.z), (hi.x, lo.z), (hi.x, hi.z), (lo.x, hi.z).
    v.emplace_back(lo.x(), y, lo.z());
    v.emplace_back(hi.x(), y, lo.z());
    v.emplace_back(hi.x(), y, hi.z());
    v.emplace_back(lo.x(), y, hi.z());
  }
  std::vector<std::array<int, 3>> f;
  for (int k = 0; k < kSeg; ++k) {
    for (int e = 0; e < 4; ++e) {
      const int a = 4 * k + e, b = 4 * k + (e + 1) % 4, c = a + 4, d = b + 4;
      f.push_back({a, c, b});
      f.push_back({b, c, d});
    }
  }
  f.push_back({0, 1, 2});  // end caps
  f.push_back({0, 2, 3});
  const int n = 4 * kSeg;
  f.push_back({n, n + 2, n + 1});
  f.push_back({n, n + 3, n + 2});
  std::ofstream out(file, std::ios::binary);
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
      << "comment stand-in\nelement vertex " << v.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
      << "element face " << f.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& p : v) {
    if (binary) {
      const float xyz[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()),
                            static_cast<float>(p.z())};
      out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
      out.put(static_cast<char>(200));
    } else {
      out << p.x() << " " << p.y() << " " << p.z() << " 200\n";
    }
  }
  for (const auto& t : f) {
    if (binary) {
      out.put(3);
      const std::int32_t idx[3] = {t[0], t[1], t[2]};
      out.write(reinterpret_cast<const char*>(idx), sizeof idx);
    } else {
      out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    }
  }
}

TEST(YcbMeshTest, RealMeshDirectoryBuildsConvexPiecesInTheCentroidFrame) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("ifl_ycb_mesh_" + std::to_string(::getpid()));
  ::setenv("IFL_YCB_PIECE_CACHE", (dir / "cache").c_str(), 1);
  // The "apple": a 0.05 x 0.05 x 0.08 box whose mesh origin is off its centroid, like YCB's.
  WritePlyBox(dir / "013_apple/google_16k/nontextured.ply", Vec3(-0.01, -0.02, 0.0),
              Vec3(0.04, 0.03, 0.08), false);
  // The "banana": a long binary box; convex, so one piece.
  WritePlyBox(dir / "011_banana/google_16k/nontextured.ply", Vec3(0, 0, 0), Vec3(0.03, 0.16, 0.03),
              true);
  const sim::TwinOptions opt = YcbTwinOptions();
  sim::Scene s;
  s.ycb_mesh_dir = dir.string();
  s.objects.push_back(MakeYcbObject(0, {ObjectKind::kApple, "red"}, 0.0, -0.5, 0.0));
  s.objects[0].pose.position.z() = 0.04;  // the stand-in rests with its centroid at 0.04
  s.objects.push_back(MakeYcbObject(1, {ObjectKind::kBanana, "yellow"}, 0.15, -0.5, 0.0));
  s.objects[1].pose.position.z() = 0.015;
  auto model = sim::TwinModel::Build(s, opt);
  ASSERT_TRUE(model) << model.error().message;
  const std::string& xml = (*model)->mjcf();
  EXPECT_THAT(xml, HasSubstr("type=\"mesh\" mesh=\"apple/0\""));
  EXPECT_THAT(xml, HasSubstr("mesh=\"banana/0\""));
  EXPECT_THAT(xml, ::testing::Not(HasSubstr("mesh=\"apple/1\"")));
  EXPECT_THAT(xml, ::testing::Not(HasSubstr("mesh=\"banana/1\"")));
  // The shape says the same as the mesh: bounds about the centroid, resting height.
  const auto apple = sim::YcbShapeOf(s, ObjectKind::kApple);
  EXPECT_NEAR(apple->com_height, 0.04, 1e-9);
  EXPECT_NEAR(apple->extents.x(), 0.05, 1e-6);
  EXPECT_NEAR(apple->bounds_min.y(), -0.025, 1e-9);
  EXPECT_NEAR(LowestPoint(*apple, s.objects[0].pose), 0.0, 1e-6);
  // Resting where the centroid frame says: nothing moves while settling.
  sim::WorldState state;
  for (const auto& o : s.objects) state.objects.push_back({o.name, o.pose});
  auto settled = sim::SettleState(s, state, opt);
  ASSERT_TRUE(settled) << settled.error().message;
  EXPECT_NEAR(settled->state.objects[0].pose.position.z(), 0.04, 1e-3);
  EXPECT_NEAR(settled->state.objects[1].pose.position.z(), 0.015, 1e-3);
  EXPECT_TRUE(settled->Touching("object_0", "table"));
  // The mesh apple (0.05 wide) is grasped and held by its centre.
  sim::Twin twin(*model);
  const auto a = twin.AnalyzeGrasp("object_0", MakeGrasp(0, 0, 0));
  EXPECT_EQ(a.outcome, sim::GraspAnalysis::Outcome::kHolds);
  EXPECT_NEAR(a.width, 0.05, 1e-3);
  EXPECT_TRUE(twin.Step(Pick("object_0", MakeGrasp(0, 0, 0)), 0).empty());

  // Errors name the file.
  s.ycb_mesh_dir = (dir / "missing").string();
  auto missing = sim::TwinModel::Build(s, opt);
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error().message + missing.error().where, HasSubstr("013_apple"));
  const auto broken = dir / "broken";
  {
    std::filesystem::create_directories(broken / "013_apple/google_16k");
    std::ofstream bad(broken / "013_apple/google_16k/nontextured.ply");
    bad << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
           "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
           "end_header\n0 0 0\n1 0 0\n";
  }
  s.ycb_mesh_dir = broken.string();
  auto truncated = sim::TwinModel::Build(s, opt);
  ASSERT_FALSE(truncated);
  EXPECT_THAT(truncated.error().message, HasSubstr("truncated"));
  ::unsetenv("IFL_YCB_PIECE_CACHE");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ifl::ycb
