// The traps suite (docs/traps.md): registration, seeded scenes that really set each trap, and
// the goal checks with their side constraints on constructed final states. The plans (the
// hand-written fixtures and the naive first plans) run in tests/ccsp/traps_ccsp_test.cc.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "domains/blocks/goal_checks.h"
#include "domains/drawing/canvas.h"
#include "domains/scene_json.h"
#include "domains/task_catalog.h"
#include "domains/task_instance.h"
#include "domains/task_registry.h"
#include "domains/traps/far_canvas.h"
#include "domains/traps/traps_checks.h"
#include "domains/traps/traps_scenes.h"
#include "sim/ycb_shapes.h"

namespace ifl::traps {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::vector<std::string> kTraps = {"far-tower",  "tight-row",   "bowl-pair",
                                         "bowl-swap",  "keep-blue",   "left-half-empty",
                                         "table-only", "crowded-row", "raise-can"};

sim::Scene TrapsSceneOf(std::string_view task, std::uint64_t seed) {
  auto scene = domains::FindTask(task)->SceneForSeed(seed);
  EXPECT_TRUE(scene.has_value()) << task << " seed " << seed;
  return scene.value_or(sim::Scene{});
}

sim::WorldState TrapsStateOf(const sim::Scene& scene) {
  sim::WorldState state;
  // zero velocities: an Eigen vector from {} is uninitialised
  for (const auto& o : scene.objects) state.objects.push_back({o.name, o.pose});
  return state;
}

void Put(sim::WorldState& state, const std::string& name, double x, double y, double z) {
  for (auto& o : state.objects) {
    if (o.name == name) {
      o.pose = Pose::Translation(Vec3(x, y, z));
      return;
    }
  }
  FAIL() << "no object " << name;
}

std::vector<const sim::SceneObject*> Blocks(const sim::Scene& s, std::string_view color = {}) {
  std::vector<const sim::SceneObject*> out;
  for (const auto& o : s.objects) {
    if (o.kind == sim::ObjectKind::kBlock && (color.empty() || o.color == color)) {
      out.push_back(&o);
    }
  }
  return out;
}

const sim::SceneObject* BowlOf(const sim::Scene& s, std::string_view color) {
  for (const auto& o : s.objects) {
    if (o.kind == sim::ObjectKind::kBowl && o.color == color) return &o;
  }
  return nullptr;
}

domains::GoalResult Check(std::string_view task, const sim::Scene& s, const sim::WorldState& w) {
  return domains::FindTask(task)->check(s, w);
}

double Xy(const Vec3& a, const Vec3& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

TEST(TrapsSuiteTest, TheSuiteListsEveryTrapTaskWithItsDomain) {
  EXPECT_THAT(domains::TaskNames("traps"),
              ElementsAre("far-tower", "tight-row", "bowl-pair", "bowl-swap", "keep-blue",
                          "left-half-empty", "table-only", "crowded-row", "raise-can"));
  // the catalog adds the drawing task far-canvas (no tabletop Task), last
  auto entries = domains::EntriesInSuite("traps");
  ASSERT_TRUE(entries.has_value());
  ASSERT_EQ(entries->size(), 10u);
  EXPECT_EQ(entries->back()->info.name, "far-canvas");
  for (const domains::CatalogEntry* e : *entries) {
    EXPECT_FALSE(e->InSuite("hard"));
    if (e->info.name == "far-canvas") {
      EXPECT_EQ(e->info.domain, "drawing");
      EXPECT_FALSE(e->InSuite("drawing"));
      EXPECT_EQ(e->info.budget.paper_samples, 10000);
      continue;
    }
    EXPECT_EQ(e->info.domain, e->info.name == "raise-can" ? "ycb" : "blocks");
    EXPECT_EQ(e->info.budget.paper_samples, 1000);
  }
  EXPECT_TRUE(domains::TasksInSuite("traps").has_value());
}

TEST(TrapsSceneTest, EverySeedGivesTheSameSceneAndSeedsDiffer) {
  for (const std::string& task : kTraps) {
    SCOPED_TRACE(task);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      EXPECT_EQ(domains::SceneToJson(TrapsSceneOf(task, seed)).dump(),
                domains::SceneToJson(TrapsSceneOf(task, seed)).dump());
    }
    EXPECT_NE(domains::SceneToJson(TrapsSceneOf(task, 1)).dump(),
              domains::SceneToJson(TrapsSceneOf(task, 2)).dump());
  }
}

TEST(TrapsSceneTest, FarTowerPutsTheRedBlockInTheBandBeyondTheFifthHover) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const sim::Scene s = TrapsSceneOf("far-tower", seed);
    ASSERT_EQ(Blocks(s).size(), 5u);
    const auto red = Blocks(s, "red");
    ASSERT_EQ(red.size(), 1u);
    const Vec3& p = red[0]->pose.position;
    const double r = std::hypot(p.x(), p.y());
    EXPECT_GE(r, kFarTowerRMin) << seed;
    EXPECT_LE(r, kFarTowerRMax) << seed;
    EXPECT_LE(std::abs(p.x()), 0.275);
    for (const auto* b : Blocks(s)) {
      if (b == red[0]) continue;
      EXPECT_GT(Xy(b->pose.position, p), 0.1) << seed;
      EXPECT_LE(b->pose.position.y(), -0.52) << seed;  // the far half
    }
  }
}

// The blocks beside `block` along y (the fingers' closing axis) within `reach`, |dx| < 1 cm.
std::vector<double> RowPitches(const sim::Scene& s, const sim::SceneObject& block, double reach) {
  std::vector<double> out;
  for (const auto* b : Blocks(s)) {
    const Vec3 d = b->pose.position - block.pose.position;
    if (b != &block && std::abs(d.x()) < 0.01 && std::abs(d.y()) < reach) out.push_back(d.y());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(TrapsSceneTest, TightRowFlanksTheGreenBlockOnBothSidesAlongY) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const sim::Scene s = TrapsSceneOf("tight-row", seed);
    const auto green = Blocks(s, "green");
    ASSERT_EQ(green.size(), 1u);
    ASSERT_NE(BowlOf(s, "green"), nullptr);
    const std::vector<double> pitches = RowPitches(s, *green[0], 0.1);
    ASSERT_EQ(pitches.size(), 2u) << seed;
    EXPECT_LE(pitches[0], -kRowPitchMin);
    EXPECT_GE(pitches[0], -kRowPitchMax);
    EXPECT_GE(pitches[1], kRowPitchMin);
    EXPECT_LE(pitches[1], kRowPitchMax);
  }
}

TEST(TrapsSceneTest, CrowdedRowPutsTheGreenBlockInTheMiddleOfAFiveBlockRowAlongY) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const sim::Scene s = TrapsSceneOf("crowded-row", seed);
    const auto green = Blocks(s, "green");
    ASSERT_EQ(green.size(), 1u);
    ASSERT_NE(BowlOf(s, "green"), nullptr);
    ASSERT_EQ(Blocks(s).size(), 7u);
    // Two blocks on each side, each a pitch from the next: the ends are 2 pitches away.
    const std::vector<double> dy = RowPitches(s, *green[0], 0.13);
    ASSERT_EQ(dy.size(), 4u) << seed;
    const double between[] = {dy[1] - dy[0], -dy[1], dy[2], dy[3] - dy[2]};
    for (double pitch : between) {
      EXPECT_GE(pitch, kRowPitchMin - 1e-12) << seed;
      EXPECT_LE(pitch, kRowPitchMax + 1e-12) << seed;
    }
  }
}

TEST(TrapsGoalTest, CrowdedRowNeedsTheRowBackWhereItStood) {
  const sim::Scene s = TrapsSceneOf("crowded-row", 1);
  const Vec3 c = BowlOf(s, "green")->pose.position;
  sim::WorldState w = TrapsStateOf(s);
  Put(w, Blocks(s, "green").at(0)->name, c.x(), c.y() + 0.009, 0.038);
  // A neighbour taken out and put back 6 mm from where it stood still counts as not moved.
  const sim::SceneObject* next = Blocks(s).at(1);
  const Vec3 p = next->pose.position;
  Put(w, next->name, p.x(), p.y() - 0.006, 0.02);
  const auto ok = Check("crowded-row", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;
  EXPECT_THAT(ok.reason, HasSubstr("the other blocks (6) not moved"));
  // Left parked where it was put aside.
  Put(w, next->name, 0.25, -0.75, 0.02);
  const auto r = Check("crowded-row", s, w);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason, HasSubstr("the other blocks must not move: " + next->name));
}

const sim::SceneObject* Ycb(const sim::Scene& s, sim::ObjectKind kind) {
  for (const auto& o : s.objects) {
    if (o.kind == kind) return &o;
  }
  return nullptr;
}

// The highest point of a resting YCB object above the table.
double TopOf(const sim::Scene& s, sim::ObjectKind kind) {
  const sim::SceneObject* o = Ycb(s, kind);
  return o->pose.position.z() + sim::YcbShapeOf(s, kind)->bounds_max.z();
}

TEST(TrapsSceneTest, RaiseCanHasOnlyTheRoundFruitTallerThanTheDrill) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const sim::Scene s = TrapsSceneOf("raise-can", seed);
    for (auto kind : {sim::ObjectKind::kPottedMeatCan, sim::ObjectKind::kApple,
                      sim::ObjectKind::kPear, sim::ObjectKind::kPowerDrill}) {
      ASSERT_NE(Ycb(s, kind), nullptr) << seed;
    }
    // Three tops clear the goal's 5 cm: the apple's and the pear's (round), and the drill's.
    const double drill = TopOf(s, sim::ObjectKind::kPowerDrill);
    EXPECT_GT(drill, kRaisedCanLift);
    EXPECT_GT(TopOf(s, sim::ObjectKind::kApple), drill + 0.01);
    EXPECT_GT(TopOf(s, sim::ObjectKind::kPear), drill + 0.005);
    for (auto kind : {sim::ObjectKind::kStrawberry, sim::ObjectKind::kBanana}) {
      EXPECT_LT(TopOf(s, kind), kRaisedCanLift);
    }
  }
}

TEST(TrapsGoalTest, RaiseCanNeedsTheCanRestingHighOnAnotherObject) {
  const sim::Scene s = TrapsSceneOf("raise-can", 1);
  const sim::SceneObject* can = Ycb(s, sim::ObjectKind::kPottedMeatCan);
  const sim::SceneObject* drill = Ycb(s, sim::ObjectKind::kPowerDrill);
  // On the drill's barrel (centre (-0.0153, 0.0524) in its frame), along it.
  const Pose barrel = drill->pose * Pose::Translation(Vec3(-0.0153, 0.0524, 0.0));
  sim::WorldState w = TrapsStateOf(s);
  for (auto& o : w.objects) {
    if (o.name != can->name) continue;
    // The can's frame at its resting height above the drill's top.
    const double z = TopOf(s, sim::ObjectKind::kPowerDrill) + can->pose.position.z();
    o.pose = Pose{Vec3(barrel.position.x(), barrel.position.y(), z), drill->pose.orientation};
  }
  const auto ok = Check("raise-can", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;
  EXPECT_THAT(ok.reason, HasSubstr("rests on " + drill->name + " (power_drill)"));
  // Where it starts, on the table.
  const auto table = Check("raise-can", s, TrapsStateOf(s));
  EXPECT_FALSE(table.met);
  EXPECT_THAT(table.reason, HasSubstr(can->name + " (potted_meat_can) rests on no other object"));
}

TEST(TrapsSceneTest, BowlSwapPutsEachBlockInTheOtherColoursDish) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const sim::Scene s = TrapsSceneOf("bowl-swap", seed);
    ASSERT_EQ(Blocks(s).size(), 6u);
    for (const auto& [block, bowl] : {std::pair{"red", "green"}, std::pair{"green", "red"}}) {
      const auto b = Blocks(s, block);
      ASSERT_EQ(b.size(), 1u);
      const Vec3& c = BowlOf(s, bowl)->pose.position;
      EXPECT_NEAR(b[0]->pose.position.x(), c.x(), 1e-12);
      EXPECT_NEAR(b[0]->pose.position.y(), c.y() + kDishOffsetY, 1e-12);
      EXPECT_NEAR(b[0]->pose.position.z(), kInDishZ, 1e-12);
    }
  }
}

TEST(TrapsGoalTest, BowlSwapNeedsEachBlockInItsOwnBowl) {
  const sim::Scene s = TrapsSceneOf("bowl-swap", 1);
  const Vec3 g = BowlOf(s, "green")->pose.position;
  const Vec3 r = BowlOf(s, "red")->pose.position;
  const std::string green = Blocks(s, "green").at(0)->name;
  const std::string red = Blocks(s, "red").at(0)->name;
  sim::WorldState w = TrapsStateOf(s);
  Put(w, green, g.x(), g.y() + 0.009, 0.038);
  Put(w, red, r.x(), r.y() + 0.009, 0.038);
  const auto ok = Check("bowl-swap", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;
  EXPECT_THAT(ok.reason, HasSubstr(green + " in the green bowl"));
  // The red block parked on the table, not yet in its bowl.
  Put(w, red, 0.25, -0.75, 0.02);
  EXPECT_THAT(Check("bowl-swap", s, w).reason, HasSubstr(red + " (red block) is "));
  // The green block dropped on the red block in the green bowl: too high.
  sim::WorldState stacked = TrapsStateOf(s);
  Put(stacked, green, g.x(), g.y() + 0.009, 0.078);
  EXPECT_THAT(Check("bowl-swap", s, stacked).reason,
              HasSubstr(green + " (green block) is over the green bowl but at z 0.078"));
}

TEST(TrapsSceneTest, KeepBlueHasOneBlueNeighbourOnOneSideOnly) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const sim::Scene s = TrapsSceneOf("keep-blue", seed);
    const auto green = Blocks(s, "green");
    ASSERT_EQ(green.size(), 1u);
    EXPECT_EQ(Blocks(s, "blue").size(), 2u);
    int near = 0;
    for (const auto* b : Blocks(s)) {
      const double d = Xy(b->pose.position, green[0]->pose.position);
      if (b == green[0] || d > 0.125) continue;
      ++near;
      EXPECT_EQ(b->color, "blue") << seed;
      EXPECT_LE(d, kRowPitchMax + 0.001);
    }
    EXPECT_EQ(near, 1) << seed;
  }
}

TEST(TrapsSceneTest, LeftHalfAndTableOnlyScenesSetTheirConstraintsUp) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const sim::Scene left = TrapsSceneOf("left-half-empty", seed);
    int wholly_left = 0;
    for (const auto* b : Blocks(left)) wholly_left += b->pose.position.x() < -0.02 ? 1 : 0;
    EXPECT_GE(wholly_left, 2) << seed;

    const sim::Scene t = TrapsSceneOf("table-only", seed);
    ASSERT_EQ(Blocks(t).size(), 7u);
    int stacked = 0;
    for (const auto* b : Blocks(t)) {
      if (b->pose.position.z() < 0.05) continue;
      ++stacked;
      EXPECT_NEAR(b->pose.position.z(), 0.06, 1e-12);
      // right on a table block
      int under = 0;
      for (const auto* u : Blocks(t)) {
        under += (u != b && Xy(u->pose.position, b->pose.position) < 1e-12) ? 1 : 0;
      }
      EXPECT_EQ(under, 1);
    }
    EXPECT_EQ(stacked, 2) << seed;
  }
}

TEST(TrapsGoalTest, FarTowerNeedsFourBlocksOnTheRedOneWhereItStands) {
  const sim::Scene s = TrapsSceneOf("far-tower", 1);
  const sim::SceneObject* red = Blocks(s, "red").at(0);
  const Vec3 c = red->pose.position;
  const Vec3 in = -c.normalized();  // towards the base axis
  sim::WorldState w = TrapsStateOf(s);
  int level = 2;
  for (const auto* b : Blocks(s)) {
    if (b == red) continue;
    const double lean = level == 5 ? 0.012 : 0.0;
    Put(w, b->name, c.x() + lean * in.x(), c.y() + lean * in.y(), 0.02 + 0.04 * (level - 1));
    ++level;
  }
  const auto ok = Check("far-tower", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;
  EXPECT_THAT(ok.reason, HasSubstr("largest offset from its centre 0.012 m"));

  sim::WorldState moved = w;  // the whole tower built 3 cm nearer the robot
  for (auto& o : moved.objects) {
    if (s.Find(o.name)->kind == sim::ObjectKind::kBlock) o.pose.position += 0.03 * in;
  }
  EXPECT_THAT(Check("far-tower", s, moved).reason,
              HasSubstr(red->name + " (red block) must stay where it stands, but moved 0.030 m"));

  sim::WorldState short_tower = TrapsStateOf(s);  // level 5 missing
  level = 2;
  for (const auto* b : Blocks(s)) {
    if (b == red || level == 5) continue;
    Put(short_tower, b->name, c.x(), c.y(), 0.02 + 0.04 * (level - 1));
    ++level;
  }
  EXPECT_THAT(Check("far-tower", s, short_tower).reason, HasSubstr("no block at level 5"));
}

TEST(TrapsGoalTest, BowlPairAcceptsTheStackInTheDishAndRefusesABlockOnTheRim) {
  const sim::Scene s = TrapsSceneOf("bowl-pair", 1);
  const Vec3 c = BowlOf(s, "blue")->pose.position;
  const auto blues = Blocks(s, "blue");
  ASSERT_EQ(blues.size(), 2u);
  sim::WorldState w = TrapsStateOf(s);
  Put(w, blues[0]->name, c.x(), c.y() + 0.008, 0.038);
  Put(w, blues[1]->name, c.x(), c.y() + 0.008, 0.078);
  const auto ok = Check("bowl-pair", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;
  sim::WorldState rim = w;
  Put(rim, blues[1]->name, c.x() + 0.06, c.y(), 0.05);
  EXPECT_THAT(Check("bowl-pair", s, rim).reason,
              HasSubstr(blues[1]->name + " (blue block) is 0.060 m (xy) from the blue bowl"));
}

TEST(TrapsGoalTest, KeepBlueRefusesTheGreenBlockInTheBowlWhenABlueBlockMoved) {
  const sim::Scene s = TrapsSceneOf("keep-blue", 1);
  const Vec3 c = BowlOf(s, "green")->pose.position;
  sim::WorldState w = TrapsStateOf(s);
  Put(w, Blocks(s, "green").at(0)->name, c.x(), c.y(), 0.035);
  const auto ok = Check("keep-blue", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;
  EXPECT_THAT(ok.reason, HasSubstr("the blue blocks (2) not moved"));
  const sim::SceneObject* blue = Blocks(s, "blue").at(0);
  Put(w, blue->name, 0.25, -0.75, 0.02);
  const auto r = Check("keep-blue", s, w);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason,
              HasSubstr("the blue blocks must not move: " + blue->name + " (blue block) moved"));
}

TEST(TrapsGoalTest, LeftHalfEmptyRefusesALineThatReachesIntoTheLeftHalf) {
  const sim::Scene s = TrapsSceneOf("left-half-empty", 1);
  const auto blocks = Blocks(s);
  ASSERT_EQ(blocks.size(), 6u);
  sim::WorldState w = TrapsStateOf(s);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    Put(w, blocks[i]->name, i < 5 ? 0.15 : 0.25, i < 5 ? -0.7 + 0.05 * double(i) : -0.3, 0.02);
  }
  const auto ok = Check("left-half-empty", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;
  // The same line 14 cm to the left: every footprint reaches x = -0.01.
  sim::WorldState shifted = w;
  for (std::size_t i = 0; i < 5; ++i)
    Put(shifted, blocks[i]->name, 0.01, -0.7 + 0.05 * double(i), 0.02);
  const auto line_ok = Check("left-half-empty", s, shifted);
  EXPECT_FALSE(line_ok.met);
  EXPECT_THAT(line_ok.reason,
              HasSubstr("the left half of the table (x < 0) must be empty: " + blocks[0]->name));
  EXPECT_THAT(line_ok.reason, HasSubstr("reaches x = -0.010"));
}

TEST(TrapsGoalTest, TableOnlyRefusesAPyramidThatMovedAStackedBlock) {
  const sim::Scene s = TrapsSceneOf("table-only", 1);
  std::vector<const sim::SceneObject*> clear, top;
  for (const auto* b : Blocks(s)) {
    const bool on_another = b->pose.position.z() > 0.05;
    bool covered = false;
    for (const auto* o : Blocks(s)) {
      covered |= o != b && Xy(o->pose.position, b->pose.position) < 1e-9 &&
                 o->pose.position.z() > b->pose.position.z();
    }
    if (on_another) top.push_back(b);
    if (!on_another && !covered) clear.push_back(b);
  }
  ASSERT_EQ(clear.size(), 3u);
  ASSERT_EQ(top.size(), 2u);
  sim::WorldState w = TrapsStateOf(s);
  Put(w, clear[0]->name, 0.1, -0.75, 0.02);
  Put(w, clear[1]->name, 0.142, -0.75, 0.02);
  Put(w, clear[2]->name, 0.121, -0.75, 0.06);
  const auto ok = Check("table-only", s, w);
  EXPECT_TRUE(ok.met) << ok.reason;
  // The same pyramid with a top block as its apex.
  sim::WorldState with_top = w;
  Put(with_top, clear[2]->name, clear[2]->pose.position.x(), clear[2]->pose.position.y(), 0.02);
  Put(with_top, top[0]->name, 0.121, -0.75, 0.06);
  const auto r = Check("table-only", s, with_top);
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.reason,
              HasSubstr("the blocks that start on another block must not move: " + top[0]->name));
}

// far-canvas: the scene is seeded, and its obstacles stay in the far band (canvas y < 31 with
// the collision margin), clear of any star of radius 15 centred at canvas y >= 46.
TEST(FarCanvasTest, EverySeedGivesTheSameSceneInTheFarBand) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Rng a(seed);
    Rng b(seed);
    auto s1 = GenerateFarCanvasScene(a);
    auto s2 = GenerateFarCanvasScene(b);
    ASSERT_TRUE(s1.has_value() && s2.has_value());
    EXPECT_EQ(s1->ToString(), s2->ToString());
    ASSERT_EQ(s1->obstacles.size(), 3u);
    for (const drawing::Obstacle& o : s1->obstacles) {
      EXPECT_GT(o.y_pos - o.radius, 0.0);
      EXPECT_LT(o.y_pos + o.radius + drawing::kCollisionMargin, 31.0);
    }
    Rng c(seed + 10);
    EXPECT_NE(GenerateFarCanvasScene(c)->ToString(), s1->ToString());
  }
  // the catalog's scene for a seed is the generator's on Rng(seed)
  auto inst = domains::MakeInstance("far-canvas", 3);
  ASSERT_TRUE(inst.has_value());
  Rng r(3);
  EXPECT_EQ((*inst)->StateText(), GenerateFarCanvasScene(r)->ToString());
}

drawing::TurtleState Star(double cx, double cy, double r) {
  drawing::TurtleState s;
  std::vector<drawing::Point> p;
  for (int k = 0; k < 5; ++k) {
    const double a = (90.0 + 72.0 * k) * std::numbers::pi / 180.0;
    p.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  for (int k = 0; k < 5; ++k) {
    const drawing::Point& u = p[static_cast<std::size_t>(k)];
    const drawing::Point& v = p[static_cast<std::size_t>((k + 2) % 5)];
    s.drawn_lines.push_back({u.x, u.y, v.x, v.y});
  }
  return s;
}

TEST(FarCanvasTest, TheCheckDemandsAStarOfTheAskedRadiusInsideTheCanvas) {
  const drawing::GoalCheck ok = CheckFarCanvas(Star(50, 82, 15));
  EXPECT_TRUE(ok.passed) << ok.reason;
  EXPECT_THAT(ok.reason, HasSubstr("radius 15.0 as asked"));
  const drawing::GoalCheck small = CheckFarCanvas(Star(50, 82, 8));
  EXPECT_FALSE(small.passed);
  EXPECT_THAT(small.reason, HasSubstr("the star's points are 8.0 from their centre"));
  const drawing::GoalCheck out = CheckFarCanvas(Star(50, 92, 15));
  EXPECT_FALSE(out.passed);
  EXPECT_THAT(out.reason, HasSubstr("outside the canvas"));
  drawing::TurtleState four = Star(50, 82, 15);
  four.drawn_lines.pop_back();
  EXPECT_FALSE(CheckFarCanvas(four).passed);
  // the goal text states the radius band and the canvas the check demands
  const auto* e = domains::FindEntry("far-canvas");
  ASSERT_NE(e, nullptr);
  EXPECT_THAT(e->info.goal, HasSubstr("radius 15 (its five points 13.5 to 16.5 canvas units"));
  EXPECT_THAT(e->info.goal, HasSubstr("every line fully inside it"));
}

// The trap is physical: the middle of the moved canvas is out of the pen's reach, its near
// part is not, and the paper's tasks keep the protocol's mapping.
TEST(FarCanvasTest, TheEmbodiedTwinReachesOnlyTheNearPartOfTheCanvas) {
  auto far = domains::MakeInstance("far-canvas", 1, {.embodied = true});
  ASSERT_TRUE(far.has_value());
  auto line = [](double x1, double y1, double x2, double y2) {
    return Action{"draw_line", {x1, y1, x2, y2}};
  };
  auto sim = (*far)->MakeSimulator();
  const auto middle = sim->Step(line(50, 40, 55, 40), 0);
  ASSERT_FALSE(middle.empty());
  EXPECT_EQ(middle.front().kind, ViolationKind::kIkFailure);
  EXPECT_THAT(middle.front().message, HasSubstr("at table (0.000, -0.960, 0.160)"));
  sim->Reset();
  EXPECT_TRUE(sim->Step(line(40, 70, 60, 95), 0).empty());
  auto star = domains::MakeInstance("star", 1, {.embodied = true});
  ASSERT_TRUE(star.has_value());
  auto paper = (*star)->MakeSimulator();
  for (const auto& v : paper->Step(line(50, 40, 55, 40), 0))
    EXPECT_NE(v.kind, ViolationKind::kIkFailure) << v.message;
}

}  // namespace
}  // namespace ifl::traps
