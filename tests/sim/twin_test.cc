// Behaviour of the MuJoCo twin: the protocol's primitives, messages, stability, collisions
// (blocks, bowls, held objects), complete resets and execution mode.
#include "sim/twin.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>
#include <thread>
#include <vector>

namespace ifl::sim {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

SceneObject Block(const std::string& name, double x, double y, double z) {
  SceneObject o;
  o.name = name;
  o.kind = ObjectKind::kBlock;
  o.color = "red";
  o.pose = Pose::Translation(Vec3(x, y, z));
  return o;
}

SceneObject Bowl(const std::string& name, double x, double y) {
  SceneObject o;
  o.name = name;
  o.kind = ObjectKind::kBowl;
  o.color = "green";
  o.pose = Pose::Translation(Vec3(x, y, 0.03));
  return o;
}

Action Act(const std::string& name, double x, double y, double z) {
  return Action{name, {x, y, z}};
}

std::shared_ptr<const TwinModel> Build(const Scene& scene, TwinOptions options = {},
                                       PhysicsUse use = PhysicsUse::kPlanning) {
  auto model = TwinModel::Build(scene, options, use);
  EXPECT_TRUE(model.has_value()) << (model ? "" : model.error().ToString());
  return model ? *model : nullptr;
}

std::vector<std::string> Messages(const std::vector<Violation>& vs) {
  std::vector<std::string> out;
  for (const auto& v : vs) out.push_back(v.message);
  return out;
}

std::vector<Violation> RunPlan(Twin& twin, const Plan& plan) {
  std::vector<Violation> all;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    auto v = twin.Step(plan[i], static_cast<int>(i));
    all.insert(all.end(), v.begin(), v.end());
    if (!v.empty()) break;
  }
  return all;
}

Scene Stack3() {
  Scene s;
  s.objects = {Block("object_0", 0.0, -0.5, 0.02), Block("object_1", 0.0, -0.5, 0.06),
               Block("object_2", 0.0, -0.5, 0.10), Block("object_3", 0.15, -0.4, 0.02)};
  return s;
}

TEST(TwinTest, PickingABuriedBlockNamesTheBlocksAbove) {
  auto model = Build(Stack3());
  Twin twin(model);
  const auto v = twin.Step(Act("pick", 0.0, -0.5, 0.02), 4);
  EXPECT_THAT(Messages(v),
              Contains("[Twin] Collision detected between object_1 object gripper finger"));
  for (const auto& x : v) {
    EXPECT_EQ(x.kind, ViolationKind::kCollision);
    EXPECT_NE(x.entities.at(0), "object_0");  // the picked block itself is not in collision
    EXPECT_NE(x.entities.at(0), "object_3");  // a block far away is not either
    EXPECT_GT(x.values.at("penetration"), 0.0);
    EXPECT_EQ(x.values.at("step"), 4.0);
  }
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v[0].entities, (std::vector<std::string>{"object_1", "gripper finger"}));
}

TEST(TwinTest, PickingTheTopBlockIsCollisionFree) {
  auto model = Build(Stack3());
  Twin twin(model);
  EXPECT_THAT(twin.Step(Act("pick", 0.0, -0.5, 0.10), 0), IsEmpty());
  EXPECT_EQ(twin.State().held, "object_2");
}

TEST(TwinTest, PickAndPlaceOnTheTableIsFeasibleAndLandsOnTarget) {
  TwinOptions opt;
  opt.stability_check = true;
  auto model = Build(Stack3(), opt);
  Twin twin(model);
  EXPECT_THAT(twin.Step(Act("pick", 0.15, -0.4, 0.02), 0), IsEmpty());
  EXPECT_EQ(twin.State().held, "object_3");
  EXPECT_THAT(twin.Step(Act("place", -0.1, -0.6, 0.02), 1), IsEmpty());
  const WorldState s = twin.State();
  EXPECT_FALSE(s.held.has_value());
  const ObjectState* o = s.Find("object_3");
  ASSERT_NE(o, nullptr);
  EXPECT_NEAR(o->pose.position.x(), -0.1, 1e-3);
  EXPECT_NEAR(o->pose.position.y(), -0.6, 1e-3);
  EXPECT_NEAR(o->pose.position.z(), 0.02, 5e-4);  // rests on the table, no visible sink
  EXPECT_LT(AngleBetween(o->pose.orientation, Quat::Identity()), 0.02);
  // The undisturbed stack did not move.
  EXPECT_NEAR(s.Find("object_2")->pose.position.z(), 0.10, 2e-4);
}

TEST(TwinTest, PlacementOffsetBy3cmOnABlockIsUnstable) {
  Scene scene;
  scene.objects = {Block("object_0", 0.0, -0.5, 0.02), Block("object_1", 0.15, -0.5, 0.02)};
  TwinOptions opt;
  opt.stability_check = true;
  auto model = Build(scene, opt);
  Twin twin(model);
  EXPECT_THAT(twin.Step(Act("pick", 0.15, -0.5, 0.02), 0), IsEmpty());
  const auto v = twin.Step(Act("place", 0.03, -0.5, 0.06), 1);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].message, "Unstable placement");
  EXPECT_EQ(v[0].kind, ViolationKind::kUnstablePlacement);
  EXPECT_GT(v[0].values.at("drift"), 0.04);
  EXPECT_EQ(v[0].entities, (std::vector<std::string>{"object_1"}));

  // The same placement centred on the block is stable; without the check, the offset is not
  // reported.
  twin.Reset();
  EXPECT_THAT(twin.Step(Act("pick", 0.15, -0.5, 0.02), 0), IsEmpty());
  EXPECT_THAT(twin.Step(Act("place", 0.0, -0.5, 0.06), 1), IsEmpty());
  EXPECT_NEAR(twin.State().Find("object_1")->pose.position.z(), 0.06, 1e-3);

  auto lax = Build(scene);
  Twin lax_twin(lax);
  EXPECT_THAT(lax_twin.Step(Act("pick", 0.15, -0.5, 0.02), 0), IsEmpty());
  EXPECT_THAT(lax_twin.Step(Act("place", 0.03, -0.5, 0.06), 1), IsEmpty());
  EXPECT_LT(lax_twin.State().Find("object_1")->pose.position.z(), 0.05);  // it did fall
}

Plan PyramidTop() { return {Act("pick", 0.15, -0.5, 0.02), Act("place", 0.0, -0.5, 0.06)}; }

TEST(TwinTest, PyramidWithTouchingBaseIsStable) {
  Scene scene;
  scene.objects = {Block("object_0", -0.02, -0.5, 0.02), Block("object_1", 0.02, -0.5, 0.02),
                   Block("object_2", 0.15, -0.5, 0.02)};
  TwinOptions opt;
  opt.stability_check = true;
  auto model = Build(scene, opt);
  Twin twin(model);
  EXPECT_THAT(RunPlan(twin, PyramidTop()), IsEmpty());
  const WorldState s = twin.State();
  EXPECT_NEAR(s.Find("object_2")->pose.position.z(), 0.06, 1e-3);
  EXPECT_NEAR(s.Find("object_2")->pose.position.x(), 0.0, 1e-3);
  EXPECT_NEAR(s.Find("object_0")->pose.position.x(), -0.02, 1e-3);
  EXPECT_NEAR(s.Find("object_1")->pose.position.x(), 0.02, 1e-3);
}

TEST(TwinTest, PyramidWithWideBaseDropsTheTop) {
  Scene scene;
  scene.objects = {Block("object_0", -0.05, -0.5, 0.02), Block("object_1", 0.05, -0.5, 0.02),
                   Block("object_2", 0.15, -0.3, 0.02)};
  TwinOptions opt;
  opt.stability_check = true;
  auto model = Build(scene, opt);
  Twin twin(model);
  const Plan plan = {Act("pick", 0.15, -0.3, 0.02), Act("place", 0.0, -0.5, 0.06)};
  EXPECT_THAT(Messages(RunPlan(twin, plan)), Contains("Unstable placement"));
  EXPECT_LT(twin.State().Find("object_2")->pose.position.z(), 0.03);
}

TEST(TwinTest, OutOfBoundsMessagesInProtocolOrder) {
  auto model = Build(Stack3());
  Twin twin(model);
  struct Case {
    double x, y;
    const char* message;
  };
  for (const Case& c : {Case{-0.31, -0.5, "x < TABLE_BOUNDS"}, Case{0.31, -0.5, "x > TABLE_BOUNDS"},
                        Case{0.0, -0.81, "y < TABLE_BOUNDS"}, Case{0.0, -0.19, "y > TABLE_BOUNDS"},
                        Case{0.5, 0.5, "x > TABLE_BOUNDS"}}) {
    for (const char* name : {"pick", "place"}) {
      const auto v = twin.Step(Act(name, c.x, c.y, 0.02), 2);
      ASSERT_EQ(v.size(), 1u) << name << " " << c.x << " " << c.y;
      EXPECT_EQ(v[0].message, c.message);
      EXPECT_EQ(v[0].kind, ViolationKind::kOutOfBounds);
    }
  }
  // z is not checked, and the robot did not move for the rejected steps.
  EXPECT_EQ(twin.State().joints, kHomeJoints);
}

TEST(TwinTest, PlaceWithoutHoldingAndBadActions) {
  auto model = Build(Stack3());
  Twin twin(model);
  auto v = twin.Step(Act("place", 0.0, -0.6, 0.02), 0);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].message, "Tried to place while not holding an object");
  EXPECT_EQ(v[0].kind, ViolationKind::kNotHolding);

  v = twin.Step(Act("push", 0.0, -0.6, 0.02), 1);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::kUnknownAction);
  EXPECT_THAT(v[0].message, HasSubstr("push"));

  v = twin.Step(Action{"pick", {0.0, -0.5}}, 2);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::kBadArguments);
  v = twin.Step(Action{"pick", {0.0, std::string("object_1"), 0.02}}, 3);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, ViolationKind::kBadArguments);
}

TEST(TwinTest, UnreachableTargetIsAnIkFailure) {
  auto model = Build(Stack3());
  Twin twin(model);
  // Inside the table bounds in x/y but far above the arm's reach.
  const auto v = twin.Step(Act("pick", 0.0, -0.5, 1.5), 0);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].message, "IK Failure");
  EXPECT_EQ(v[0].kind, ViolationKind::kIkFailure);
  EXPECT_GT(v[0].values.at("reach"), 1.0);
}

TEST(TwinTest, GripperDescendingOntoABowlRimCollides) {
  Scene scene;
  scene.objects = {Bowl("object_0", 0.0, -0.5), Block("object_1", 0.2, -0.7, 0.02)};
  auto model = Build(scene);
  Twin twin(model);
  // The pads sit along world y (tip y + 0.041 ... 0.052, 0.011 ... 0.052 above the tip): the +y
  // pad comes down on the bowl's -y wall (the dish axis is at y = -0.5 + 0.0088).
  const auto v = twin.Step(Act("pick", 0.0, -0.595, 0.02), 0);
  EXPECT_THAT(Messages(v),
              Contains("[Twin] Collision detected between object_0 object gripper finger"));
  // Lowering a block into the bowl's middle is fine.
  twin.Reset();
  EXPECT_THAT(twin.Step(Act("pick", 0.2, -0.7, 0.02), 0), IsEmpty());
  EXPECT_THAT(twin.Step(Act("place", 0.0, -0.5, 0.03), 1), IsEmpty());
  const WorldState after = twin.State();
  const ObjectState* b = after.Find("object_1");
  ASSERT_NE(b, nullptr);
  EXPECT_NEAR(b->pose.position.x(), 0.0, 0.01);
  EXPECT_NEAR(b->pose.position.y(), -0.5, 0.01);
  EXPECT_NEAR(b->pose.position.z(), 0.038, 0.002);  // on the bowl floor (top at z = 0.018)
}

TEST(TwinTest, HeldObjectCollisionsAreNamed) {
  Scene scene;
  scene.objects = {Block("object_0", 0.0, -0.5, 0.02), Block("object_1", 0.15, -0.5, 0.02)};
  auto model = Build(scene);
  Twin twin(model);
  EXPECT_THAT(twin.Step(Act("pick", 0.15, -0.5, 0.02), 0), IsEmpty());
  // Releasing with the held block pushed into object_0.
  const auto v = twin.Step(Act("place", 0.0, -0.5, 0.0), 1);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v[0].message, "[Twin] Collision detected between object_0 object held object");
  EXPECT_EQ(v[0].entities, (std::vector<std::string>{"object_0", "held object", "object_1"}));
}

TEST(TwinTest, WristCollisionsAreTheRobotArmBody) {
  Scene scene;
  scene.objects = {Block("object_0", 0.0, -0.5, 0.02)};
  auto model = Build(scene);
  Twin twin(model);
  // A grasp 16 cm below the block's centre: the fingers and the palm end up under the table
  // (not checked), the wrist (tool0 at z ≈ 0.03) inside the block.
  const auto v = twin.Step(Act("pick", 0.0, -0.5, -0.14), 0);
  EXPECT_EQ(Messages(v), (std::vector<std::string>{
                             "[Twin] Collision detected between object_0 object robot arm body"}));
  EXPECT_FALSE(twin.State().held.has_value());
}

TEST(TwinTest, LogPrefixComesFromTheOptions) {
  TwinOptions opt;
  opt.log_prefix = "[Main]";
  auto model = Build(Stack3(), opt);
  Twin twin(model);
  EXPECT_THAT(Messages(twin.Step(Act("pick", 0.0, -0.5, 0.02), 0)),
              Contains("[Main] Collision detected between object_1 object gripper finger"));
}

void ExpectIdentical(const WorldState& a, const WorldState& b) {
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].name, b.objects[i].name);
    EXPECT_TRUE(a.objects[i].pose == b.objects[i].pose) << a.objects[i].name;
    EXPECT_EQ(a.objects[i].linear_velocity, b.objects[i].linear_velocity) << a.objects[i].name;
    EXPECT_EQ(a.objects[i].angular_velocity, b.objects[i].angular_velocity) << a.objects[i].name;
  }
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.held, b.held);
}

TEST(TwinTest, ResetLeavesNoTrace) {
  Scene scene;
  scene.objects = {Block("object_0", -0.02, -0.5, 0.02), Block("object_1", 0.02, -0.5, 0.02),
                   Block("object_2", 0.15, -0.5, 0.02), Block("object_3", -0.15, -0.4, 0.02),
                   Bowl("object_4", 0.1, -0.7)};
  TwinOptions opt;
  opt.stability_check = true;
  auto model = Build(scene, opt);
  const Plan probe = {Act("pick", 0.15, -0.5, 0.02), Act("place", 0.0, -0.5, 0.06),
                      Act("pick", -0.15, -0.4, 0.02), Act("place", 0.1, -0.7, 0.03)};

  Twin fresh(model);
  const WorldState initial = fresh.State();
  std::vector<std::vector<Violation>> expected;
  for (std::size_t i = 0; i < probe.size(); ++i) expected.push_back(fresh.Step(probe[i], i));
  const WorldState expected_state = fresh.State();

  Twin used(model);
  // A disturbing sample: knock the pyramid base apart with an offset drop, leave the arm far
  // away and an object held.
  for (const Action& a : Plan{Act("pick", 0.15, -0.5, 0.02), Act("place", 0.035, -0.5, 0.06),
                              Act("pick", -0.15, -0.4, 0.02), Act("pick", 0.25, -0.75, 0.3)}) {
    used.Step(a, 0);
  }
  ASSERT_TRUE(used.State().held.has_value());
  used.Reset();
  ExpectIdentical(used.State(), initial);
  for (std::size_t i = 0; i < probe.size(); ++i) {
    EXPECT_EQ(used.Step(probe[i], i), expected[i]) << "step " << i;
  }
  ExpectIdentical(used.State(), expected_state);
}

TEST(TwinTest, TwinsOnOneModelInTwoThreadsMatchASerialRun) {
  Scene scene;
  scene.objects = {Block("object_0", -0.02, -0.5, 0.02), Block("object_1", 0.02, -0.5, 0.02),
                   Block("object_2", 0.15, -0.5, 0.02)};
  auto model = Build(scene);
  const Plan plan = {Act("pick", 0.15, -0.5, 0.02), Act("place", 0.035, -0.5, 0.06)};
  Twin serial(model);
  RunPlan(serial, plan);
  const WorldState expected = serial.State();
  WorldState results[2];
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      Twin twin(model);
      for (int k = 0; k < 3; ++k) {
        twin.Reset();
        RunPlan(twin, plan);
      }
      results[t] = twin.State();
    });
  }
  for (auto& th : threads) th.join();
  ExpectIdentical(results[0], expected);
  ExpectIdentical(results[1], expected);
  // The offset drop really moved things, so the comparison is not trivially between rest states.
  EXPECT_GT((expected.Find("object_2")->pose.position - Vec3(0.035, -0.5, 0.085)).norm(), 0.01);
}

TEST(TwinTest, ModelBuildRejectsBadScenes) {
  Scene dup;
  dup.objects = {Block("object_0", 0, -0.5, 0.02), Block("object_0", 0.1, -0.5, 0.02)};
  auto r = TwinModel::Build(dup);
  ASSERT_FALSE(r.has_value());
  EXPECT_THAT(r.error().message, HasSubstr("duplicate"));
  Scene nan;
  nan.objects = {Block("object_0", std::nan(""), -0.5, 0.02)};
  EXPECT_FALSE(TwinModel::Build(nan).has_value());
  auto ok = TwinModel::Build(Stack3());
  ASSERT_TRUE(ok.has_value());
  EXPECT_THAT((*ok)->mjcf(), HasSubstr("<freejoint name=\"object_2\"/>"));
}

TEST(TwinTest, ExecutionCarriesTheBlockAndNoiseIsSeeded) {
  Scene scene;
  scene.objects = {Block("object_0", 0.0, -0.5, 0.02), Block("object_1", 0.15, -0.5, 0.02)};
  auto model = Build(scene);
  const Plan plan = {Act("pick", 0.15, -0.5, 0.02), Act("place", 0.0, -0.5, 0.06)};
  Rng rng(1);
  const ExecutionResult clean = Execute(*model, plan, {}, rng);
  ASSERT_EQ(clean.step_violations.size(), 2u);
  EXPECT_THAT(clean.step_violations[0], IsEmpty());
  EXPECT_THAT(clean.step_violations[1], IsEmpty());
  const ObjectState* top = clean.final_state.Find("object_1");
  EXPECT_NEAR(top->pose.position.x(), 0.0, 2e-3);
  EXPECT_NEAR(top->pose.position.z(), 0.06, 2e-3);

  ExecutionOptions noisy;
  noisy.place_noise_stddev = 0.01;
  Rng a(7), b(7), c(8);
  const auto ra = Execute(*model, plan, noisy, a);
  const auto rb = Execute(*model, plan, noisy, b);
  const auto rc = Execute(*model, plan, noisy, c);
  ExpectIdentical(ra.final_state, rb.final_state);
  EXPECT_FALSE(ra.final_state.Find("object_1")->pose == rc.final_state.Find("object_1")->pose);
}

// One place decides the constraint Jacobian (PhysicsUse): a planning model is sparse, an
// execution model keeps MuJoCo's default, which is the dense one at the twin's size.
TEST(TwinTest, PlanningModelsUseTheSparseJacobianExecutionTheDense) {
  auto planning = Build(Stack3());
  ASSERT_NE(planning, nullptr);
  EXPECT_EQ(planning->use(), PhysicsUse::kPlanning);
  EXPECT_EQ(planning->model()->opt.jacobian, mjJAC_SPARSE);
  auto execution = Build(Stack3(), {}, PhysicsUse::kExecution);
  ASSERT_NE(execution, nullptr);
  EXPECT_EQ(execution->use(), PhysicsUse::kExecution);
  EXPECT_EQ(execution->model()->opt.jacobian, mjJAC_AUTO);
  EXPECT_LT(execution->model()->nv, 60);  // MuJoCo's auto: dense below 60 dofs
}

// Execute computes with the execution Jacobian whichever model it is given: the same bits from
// a planning and from an execution model, although Twins on the two models land the tumbling
// block differently in round-off (with the same verdict).
TEST(TwinTest, ExecuteUsesTheExecutionJacobianOnAnyModel) {
  Scene scene;
  scene.objects = {Block("object_0", -0.05, -0.5, 0.02), Block("object_1", 0.05, -0.5, 0.02),
                   Block("object_2", 0.15, -0.3, 0.02)};
  TwinOptions opt;
  opt.stability_check = true;
  auto planning = Build(scene, opt);
  auto execution = Build(scene, opt, PhysicsUse::kExecution);
  ASSERT_NE(planning, nullptr);
  ASSERT_NE(execution, nullptr);
  const Plan plan = {Act("pick", 0.15, -0.3, 0.02), Act("place", 0.0, -0.5, 0.06)};
  Rng a(3), b(3);
  const ExecutionResult ra = Execute(*planning, plan, {}, a);
  const ExecutionResult rb = Execute(*execution, plan, {}, b);
  EXPECT_EQ(ra.step_violations, rb.step_violations);
  ExpectIdentical(ra.final_state, rb.final_state);

  Twin tp(planning), te(execution);
  const auto vp = RunPlan(tp, plan);
  EXPECT_EQ(Messages(vp), Messages(RunPlan(te, plan)));
  EXPECT_THAT(Messages(vp), Contains("Unstable placement"));
  EXPECT_FALSE(tp.State().Find("object_2")->pose == te.State().Find("object_2")->pose);
}

// The drift of placing the block picked at `from` onto `target` (stability check on with a zero
// threshold, so the violation carries the measured drift).
double PlacementDrift(const Scene& scene, const Vec3& from, const Vec3& target) {
  TwinOptions o;
  o.stability_check = true;
  o.drift_threshold = 0.0;
  auto model = Build(scene, o);
  Twin twin(model);
  EXPECT_THAT(twin.Step(Act("pick", from.x(), from.y(), from.z()), 0), IsEmpty());
  const auto v = twin.Step(Act("place", target.x(), target.y(), target.z()), 1);
  EXPECT_EQ(v.size(), 1u);
  if (v.size() != 1 || v[0].kind != ViolationKind::kUnstablePlacement) return -1.0;
  return v[0].values.at("drift");
}

// Support at a block's edge (fidelity class 6): a block whose centre is 1-2 mm inside the edge
// of the block below has its centre of mass supported and stays, as in PRoC3S (drift 0.025, the
// 2.5 cm release drop); with its centre past the edge it falls (PRoC3S: unstable from 2.2 cm).
TEST(TwinTest, BlockWithItsCentreJustInsideTheSupportEdgeStays) {
  Scene s;
  s.objects = {Block("object_0", 0.0, -0.5, 0.02), Block("object_1", 0.15, -0.4, 0.02)};
  for (const double offset : {0.018, 0.019}) {
    for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0, -1, 0)}) {
      const Vec3 target = Vec3(0.0, -0.5, 0.06) + offset * dir;
      const double drift = PlacementDrift(s, Vec3(0.15, -0.4, 0.021), target);
      EXPECT_NEAR(drift, 0.025, 0.005) << "offset " << offset << " along " << dir.transpose();
    }
  }
}

TEST(TwinTest, BlockWithItsCentrePastTheSupportEdgeFalls) {
  Scene s;
  s.objects = {Block("object_0", 0.0, -0.5, 0.02), Block("object_1", 0.15, -0.4, 0.02)};
  for (const double offset : {0.022, 0.025, 0.03}) {
    for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0, -1, 0)}) {
      const Vec3 target = Vec3(0.0, -0.5, 0.06) + offset * dir;
      const double drift = PlacementDrift(s, Vec3(0.15, -0.4, 0.021), target);
      EXPECT_GT(drift, 0.04) << "offset " << offset << " along " << dir.transpose();
    }
  }
}

// Releasing into a bowl (fidelity class 4): the block drops from its release height onto the
// floor (top at z 0.018) and stays where it lands, so the drift is the drop, as in PRoC3S
// (0.037-0.039 for a place at z = 0.05), under the 0.04 threshold.
TEST(TwinTest, BlockReleasedIntoABowlDriftsByItsDrop) {
  Scene s;
  s.objects = {Bowl("object_0", 0.0, -0.5), Block("object_1", 0.15, -0.4, 0.02)};
  // Over the dish axis (+8.8 mm in y from the reported pose) and 1 cm off it.
  for (const double dx : {0.0, 0.01}) {
    const double drift = PlacementDrift(s, Vec3(0.15, -0.4, 0.021), Vec3(dx, -0.4912, 0.05));
    EXPECT_GT(drift, 0.036) << dx;
    EXPECT_LT(drift, 0.04) << dx;
  }
  // Released at z 0.02 over the floor it drops 7 mm.
  EXPECT_NEAR(PlacementDrift(s, Vec3(0.15, -0.4, 0.021), Vec3(0.0, -0.4912, 0.02)), 0.007, 0.002);
}

}  // namespace
}  // namespace ifl::sim
