// Goal checks of the blocks tasks: each passes a constructed success and fails a near miss
// with a reason that names the object and the measured value.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "domains/blocks/goal_checks.h"
#include "domains/blocks/scene_generators.h"
#include "domains/task_registry.h"

namespace ifl::blocks {
namespace {

using ::testing::HasSubstr;

sim::Scene BlocksGoalSceneOf(std::string_view task, std::uint64_t seed = 1) {
  auto scene = domains::FindTask(task)->SceneForSeed(seed);
  EXPECT_TRUE(scene.has_value());
  return *scene;
}

// The state in which every object is still where the scene put it.
sim::WorldState BlocksGoalStateOf(const sim::Scene& scene) {
  sim::WorldState state;
  // zero velocities: an Eigen vector from {} is uninitialised
  for (const auto& o : scene.objects) state.objects.push_back({o.name, o.pose});
  return state;
}

void BlocksGoalPut(sim::WorldState& state, const std::string& name, double x, double y, double z,
                   double yaw = 0.0) {
  for (auto& o : state.objects) {
    if (o.name == name) {
      o.pose = Pose::FromXyzRpy(x, y, z, 0.0, 0.0, yaw);
      return;
    }
  }
  FAIL() << "no object " << name;
}

std::vector<std::string> BlockNames(const sim::Scene& scene, std::string_view color = {}) {
  std::vector<std::string> out;
  for (const auto& o : scene.objects) {
    if (o.kind == sim::ObjectKind::kBlock && (color.empty() || o.color == color)) {
      out.push_back(o.name);
    }
  }
  return out;
}

domains::GoalResult BlocksGoalCheck(std::string_view task, const sim::Scene& s,
                                    const sim::WorldState& w) {
  return domains::FindTask(task)->check(s, w);
}

TEST(GoalTest, InitialScenesDoNotMeetTheirGoals) {
  for (const std::string& name : domains::TaskNames("all")) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const sim::Scene s = BlocksGoalSceneOf(name, seed);
      const auto r = BlocksGoalCheck(name, s, BlocksGoalStateOf(s));
      EXPECT_FALSE(r.met) << name << " seed " << seed << ": " << r.reason;
      EXPECT_FALSE(r.reason.empty());
    }
  }
}

TEST(GoalTest, PyramidSuccessAndNearMisses) {
  const sim::Scene s = BlocksGoalSceneOf("pyramid");
  const auto b = BlockNames(s);
  sim::WorldState w = BlocksGoalStateOf(s);
  BlocksGoalPut(w, b[0], 0.0, -0.5, 0.02);
  BlocksGoalPut(w, b[1], 0.041, -0.5, 0.0205);
  BlocksGoalPut(w, b[2], 0.0215, -0.503, 0.061, 0.1);
  const auto ok = BlocksGoalCheck("pyramid", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;
  EXPECT_THAT(ok.reason, HasSubstr(b[2]));
  EXPECT_THAT(ok.reason, HasSubstr("0.041"));

  sim::WorldState apart = w;  // bases 7 cm apart: the top cannot rest on both
  BlocksGoalPut(apart, b[1], 0.07, -0.5, 0.02);
  BlocksGoalPut(apart, b[2], 0.035, -0.5, 0.06);
  const auto r1 = BlocksGoalCheck("pyramid", s, apart);
  EXPECT_FALSE(r1.met);
  EXPECT_THAT(r1.reason, HasSubstr("distance 0.070 m (allowed 0.035-0.050)"));

  sim::WorldState off = w;  // top 3 cm off the midpoint
  BlocksGoalPut(off, b[2], 0.0505, -0.5, 0.06);
  const auto r2 = BlocksGoalCheck("pyramid", s, off);
  EXPECT_FALSE(r2.met);
  EXPECT_THAT(r2.reason, HasSubstr("top offset from the"));
  EXPECT_THAT(r2.reason, HasSubstr("0.030 m (max 0.015)"));

  sim::WorldState moving = w;
  for (auto& o : moving.objects) {
    if (o.name == b[2]) o.linear_velocity = Vec3(0.2, 0, 0);
  }
  const auto r3 = BlocksGoalCheck("pyramid", s, moving);
  EXPECT_FALSE(r3.met);
  EXPECT_THAT(r3.reason, HasSubstr(b[2] + " speed 0.200 m/s"));

  sim::WorldState held = w;
  held.held = b[2];
  EXPECT_FALSE(BlocksGoalCheck("pyramid", s, held).met);
}

TEST(GoalTest, LineSuccessAndNearMiss) {
  const sim::Scene s = BlocksGoalSceneOf("line");
  const auto b = BlockNames(s);
  sim::WorldState w = BlocksGoalStateOf(s);
  for (int i = 0; i < 5; ++i)
    BlocksGoalPut(w, b[std::size_t(i)], -0.2 + 0.08 * i, -0.6 + 0.02 * i, 0.02);
  BlocksGoalPut(w, b[5], 0.25, -0.3, 0.02);
  const auto ok = BlocksGoalCheck("line", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;

  sim::WorldState bent = w;
  BlocksGoalPut(bent, b[2], -0.04, -0.52, 0.02);  // 3 cm off the line of the others
  const auto r = BlocksGoalCheck("line", s, bent);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr(b[2] + " distance from the fitted line"));
  EXPECT_THAT(r.reason, HasSubstr("(max 0.010)"));

  sim::WorldState lifted = w;  // one block on another instead of on the table
  BlocksGoalPut(lifted, b[4], 0.25, -0.3, 0.06);
  BlocksGoalPut(lifted, b[5], 0.25, -0.3, 0.02);
  const auto r2 = BlocksGoalCheck("line", s, lifted);
  EXPECT_FALSE(r2.met);
  EXPECT_THAT(r2.reason, HasSubstr("z (on the table)"));
}

TEST(GoalTest, PackingSuccessAndNearMiss) {
  const sim::Scene s = BlocksGoalSceneOf("packing");
  const auto b = BlockNames(s);
  sim::WorldState w = BlocksGoalStateOf(s);
  const double xs[] = {-0.055, 0.0, 0.055, -0.03, 0.03};
  const double ys[] = {-0.555, -0.555, -0.555, -0.47, -0.47};
  for (int i = 0; i < 5; ++i) BlocksGoalPut(w, b[std::size_t(i)], xs[i], ys[i], 0.0215);
  const auto ok = BlocksGoalCheck("packing", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;

  sim::WorldState out = w;
  BlocksGoalPut(out, b[2], 0.07, -0.555, 0.0215);  // footprint reaches x = 0.09
  const auto r = BlocksGoalCheck("packing", s, out);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr(b[2] + " footprint x offset from the square centre 0.090 m"));

  sim::WorldState turned = w;  // a 45-degree yaw makes the centred-inside block overhang
  BlocksGoalPut(turned, b[2], 0.055, -0.555, 0.0215, 0.785398);
  const auto r2 = BlocksGoalCheck("packing", s, turned);
  EXPECT_FALSE(r2.met);
  EXPECT_THAT(r2.reason, HasSubstr(b[2] + " footprint"));

  sim::Scene no_square = s;
  no_square.fixtures.clear();
  EXPECT_THAT(BlocksGoalCheck("packing", no_square, w).reason, HasSubstr("no 'packing_square'"));
}

TEST(GoalTest, UnstackSuccessAndNearMiss) {
  const sim::Scene s = BlocksGoalSceneOf("unstack", 3);
  const std::string green = BlockNames(s, "green").at(0);
  const sim::SceneObject* bowl = nullptr;
  for (const auto& o : s.objects) {
    if (o.kind == sim::ObjectKind::kBowl) bowl = &o;
  }
  ASSERT_NE(bowl, nullptr);
  const Vec3 c = bowl->pose.position;
  sim::WorldState w = BlocksGoalStateOf(s);
  BlocksGoalPut(w, green, c.x() + 0.01, c.y() - 0.01, 0.034);
  const auto ok = BlocksGoalCheck("unstack", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;
  EXPECT_THAT(ok.reason, HasSubstr(green));

  sim::WorldState beside = w;
  BlocksGoalPut(beside, green, c.x() + 0.07, c.y(), 0.02);
  const auto r = BlocksGoalCheck("unstack", s, beside);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason,
              HasSubstr(green + " distance from the green bowl centre 0.070 m (max 0.050)"));

  sim::WorldState on_top = w;  // resting on another block in the bowl: too high
  BlocksGoalPut(on_top, green, c.x(), c.y(), 0.075);
  EXPECT_THAT(BlocksGoalCheck("unstack", s, on_top).reason, HasSubstr(green + " z 0.075 m"));

  sim::WorldState held = w;
  held.held = green;
  EXPECT_THAT(BlocksGoalCheck("unstack", s, held).reason, HasSubstr("still held"));
}

TEST(GoalTest, Pyramid6SuccessAndNearMiss) {
  const sim::Scene s = BlocksGoalSceneOf("pyramid-6");
  const auto b = BlockNames(s);
  sim::WorldState w = BlocksGoalStateOf(s);
  BlocksGoalPut(w, b[0], -0.041, -0.5, 0.02);
  BlocksGoalPut(w, b[1], 0.0, -0.5, 0.02);
  BlocksGoalPut(w, b[2], 0.041, -0.5, 0.02);
  BlocksGoalPut(w, b[3], -0.0205, -0.5, 0.06);
  BlocksGoalPut(w, b[4], 0.0205, -0.5, 0.06);
  BlocksGoalPut(w, b[5], 0.0, -0.5, 0.10);
  const auto ok = BlocksGoalCheck("pyramid-6", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;

  sim::WorldState off = w;
  BlocksGoalPut(off, b[5], 0.025, -0.5, 0.10);
  const auto r = BlocksGoalCheck("pyramid-6", s, off);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr(b[5] + " offset from the"));
  EXPECT_THAT(r.reason, HasSubstr("0.025 m (max 0.015)"));

  sim::WorldState three = w;  // only a 3-block pyramid
  BlocksGoalPut(three, b[2], 0.2, -0.3, 0.02);
  BlocksGoalPut(three, b[4], 0.2, -0.4, 0.02);
  BlocksGoalPut(three, b[5], 0.2, -0.7, 0.02);
  EXPECT_FALSE(BlocksGoalCheck("pyramid-6", s, three).met);
}

TEST(GoalTest, Tower4SuccessAndNearMiss) {
  const sim::Scene s = BlocksGoalSceneOf("tower-4");
  const auto b = BlockNames(s);
  ASSERT_EQ(b.size(), 4u);
  sim::WorldState w = BlocksGoalStateOf(s);
  for (int i = 0; i < 4; ++i)
    BlocksGoalPut(w, b[std::size_t(i)], 0.1 + 0.002 * i, -0.5, 0.02 + 0.04 * i);
  const auto ok = BlocksGoalCheck("tower-4", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;

  sim::WorldState leaning = w;
  BlocksGoalPut(leaning, b[3], 0.125, -0.5, 0.14);
  const auto r = BlocksGoalCheck("tower-4", s, leaning);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr(b[3] + " offset from the bottom block " + b[0] + " 0.025 m"));
}

TEST(GoalTest, PackingTightSuccessAndNearMisses) {
  const sim::Scene s = BlocksGoalSceneOf("packing-tight");
  const auto b = BlockNames(s);
  ASSERT_EQ(b.size(), 9u);
  sim::WorldState w = BlocksGoalStateOf(s);
  for (int i = 0; i < 9; ++i) {
    BlocksGoalPut(w, b[std::size_t(i)], -0.047 + 0.047 * (i % 3), -0.547 + 0.047 * (i / 3), 0.0215);
  }
  const auto ok = BlocksGoalCheck("packing-tight", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;

  sim::WorldState out = w;
  BlocksGoalPut(out, b[8], 0.06, -0.453, 0.0215);
  const auto r = BlocksGoalCheck("packing-tight", s, out);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr(b[8] + " footprint x offset from the square centre 0.080 m"));

  sim::WorldState stacked = w;
  BlocksGoalPut(stacked, b[8], 0.0, -0.5, 0.064);  // on the centre block
  const auto r2 = BlocksGoalCheck("packing-tight", s, stacked);
  EXPECT_FALSE(r2.met);
  EXPECT_THAT(r2.reason, HasSubstr(b[8] + " z (on the table) 0.064 m"));
}

TEST(GoalTest, LineClutteredSuccessAndNearMiss) {
  const sim::Scene s = BlocksGoalSceneOf("line-cluttered");
  const auto b = BlockNames(s);
  sim::WorldState w = BlocksGoalStateOf(s);
  for (int i = 0; i < 5; ++i) BlocksGoalPut(w, b[std::size_t(i)], -0.28 + 0.06 * i, -0.505, 0.02);
  BlocksGoalPut(w, b[5], 0.25, -0.7, 0.02);
  const auto ok = BlocksGoalCheck("line-cluttered", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;

  sim::WorldState off = w;  // a straight line, but along y = -0.52
  for (int i = 0; i < 5; ++i) BlocksGoalPut(off, b[std::size_t(i)], -0.28 + 0.06 * i, -0.52, 0.02);
  const auto r = BlocksGoalCheck("line-cluttered", s, off);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr("distance from y = -0.5 0.020 m (max 0.010)"));
  EXPECT_TRUE(BlocksGoalCheck("line", s, off).met);  // ...which the paper's Line task accepts
}

TEST(GoalTest, ReachCornerSuccessAndNearMiss) {
  const sim::Scene s = BlocksGoalSceneOf("reach-corner");
  const std::string green = BlockNames(s, "green").at(0);
  sim::WorldState w = BlocksGoalStateOf(s);
  BlocksGoalPut(w, green, -0.26, -0.76, 0.02);
  const auto ok = BlocksGoalCheck("reach-corner", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;

  sim::WorldState near = w;
  BlocksGoalPut(near, green, -0.24, -0.76, 0.02);
  const auto r = BlocksGoalCheck("reach-corner", s, near);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr(green + " distance from the x = -0.3 edge 0.060 m (max 0.050)"));

  sim::WorldState fallen = w;  // off the table edge, on the floor
  BlocksGoalPut(fallen, green, -0.32, -0.76, 0.019);
  EXPECT_THAT(BlocksGoalCheck("reach-corner", s, fallen).reason, HasSubstr("edge -0.020 m"));
}

// Issue 21: each goal text now says what its check demands; these pin the check to the words.
std::string GoalText(std::string_view task) { return domains::FindTask(task)->goal; }

TEST(GoalTextTest, PackingTightSaysOneLayerAndTheCheckRefusesAStack) {
  EXPECT_THAT(GoalText("packing-tight"), HasSubstr("in one layer, flat on the table"));
  EXPECT_THAT(GoalText("packing-tight"), HasSubstr("no block on another"));
  const sim::Scene s = BlocksGoalSceneOf("packing-tight");
  const auto b = BlockNames(s);
  sim::WorldState w = BlocksGoalStateOf(s);
  // One layer, flat on the table (the square rests on the table: z 0.0215).
  for (int i = 0; i < 9; ++i) {
    BlocksGoalPut(w, b[std::size_t(i)], -0.047 + 0.047 * (i % 3), -0.547 + 0.047 * (i / 3), 0.0215);
  }
  EXPECT_TRUE(BlocksGoalCheck("packing-tight", s, w).met);
  // Two blocks on others, every footprint inside the square: the text now refuses it too.
  sim::WorldState two_layers = w;
  BlocksGoalPut(two_layers, b[7], -0.0235, -0.5, 0.0615);
  BlocksGoalPut(two_layers, b[8], 0.0235, -0.5, 0.0615);
  const auto r = BlocksGoalCheck("packing-tight", s, two_layers);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr("z (on the table)"));
}

TEST(GoalTextTest, ReachCornerNamesTheCornerTheCheckMeasures) {
  EXPECT_THAT(GoalText("reach-corner"), HasSubstr("x = -0.3 and y = -0.8"));
  EXPECT_THAT(GoalText("reach-corner"), HasSubstr("flat on the table"));
  EXPECT_THAT(GoalText("reach-corner"), HasSubstr("its centre within 5 cm"));
  const sim::Scene s = BlocksGoalSceneOf("reach-corner");
  const std::string green = BlockNames(s, "green").at(0);
  sim::WorldState w = BlocksGoalStateOf(s);
  BlocksGoalPut(w, green, -0.252, -0.752, 0.02);  // centre 4.8 cm from both edges
  EXPECT_TRUE(BlocksGoalCheck("reach-corner", s, w).met);
  // The other corner a viewer facing the robot would call far-left (x = +0.3): refused.
  sim::WorldState mirrored = w;
  BlocksGoalPut(mirrored, green, 0.26, -0.76, 0.02);
  EXPECT_FALSE(BlocksGoalCheck("reach-corner", s, mirrored).met);
  // In the corner but on another block, not flat on the table: refused.
  const std::string other = BlockNames(s, "yellow").at(0);
  sim::WorldState on_block = w;
  BlocksGoalPut(on_block, other, -0.26, -0.76, 0.02);
  BlocksGoalPut(on_block, green, -0.26, -0.76, 0.06);
  const auto r = BlocksGoalCheck("reach-corner", s, on_block);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr("z (on the table)"));
}

TEST(GoalTextTest, Pyramid6SaysTheBaseGapsTheCheckAllows) {
  EXPECT_THAT(GoalText("pyramid-6"), HasSubstr("each touching or within 1 cm of the next"));
  const sim::Scene s = BlocksGoalSceneOf("pyramid-6");
  const auto b = BlockNames(s);
  // Bases `gap` apart (centres 0.04 + gap), the upper blocks on the midpoints.
  auto pyramid = [&](double gap) {
    const double d = sim::kBlockSize + gap;
    sim::WorldState w = BlocksGoalStateOf(s);
    BlocksGoalPut(w, b[0], -d, -0.5, 0.02);
    BlocksGoalPut(w, b[1], 0.0, -0.5, 0.02);
    BlocksGoalPut(w, b[2], d, -0.5, 0.02);
    BlocksGoalPut(w, b[3], -d / 2, -0.5, 0.06);
    BlocksGoalPut(w, b[4], d / 2, -0.5, 0.06);
    BlocksGoalPut(w, b[5], 0.0, -0.5, 0.10);
    return BlocksGoalCheck("pyramid-6", s, w);
  };
  EXPECT_TRUE(pyramid(0.0).met);
  EXPECT_TRUE(pyramid(0.009).met);
  // A 1.5 cm gap: the upper blocks still overlap both bases, but the text says "within 1 cm".
  const auto r = pyramid(0.015);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr("distance"));
}

}  // namespace
}  // namespace ifl::blocks
