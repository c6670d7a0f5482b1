// Scene generators, belief text, scene JSON and the task registry of the blocks domain.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "domains/blocks/belief_text.h"
#include "domains/blocks/colors.h"
#include "domains/blocks/scene_generators.h"
#include "domains/scene_json.h"
#include "domains/task_registry.h"

namespace ifl::blocks {
namespace {

using sim::ObjectKind;
using ::testing::HasSubstr;

sim::Scene SceneOf(std::string_view task, std::uint64_t seed) {
  const domains::Task* t = domains::FindTask(task);
  EXPECT_NE(t, nullptr) << task;
  auto scene = t->SceneForSeed(seed);
  EXPECT_TRUE(scene.has_value()) << scene.error().ToString();
  return *scene;
}

bool SamePoses(const sim::Scene& a, const sim::Scene& b) {
  if (a.objects.size() != b.objects.size()) return false;
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    if (a.objects[i].name != b.objects[i].name || a.objects[i].color != b.objects[i].color ||
        !(a.objects[i].pose == b.objects[i].pose)) {
      return false;
    }
  }
  return true;
}

TEST(RegistryTest, NamesSuitesAndLookup) {
  EXPECT_THAT(domains::TaskNames("paper"),
              ::testing::ElementsAre("pyramid", "line", "packing", "unstack", "ycb-packing",
                                     "ycb-stacking"));
  EXPECT_THAT(domains::TaskNames("hard"),
              ::testing::ElementsAre("unstack-deep", "pyramid-6", "tower-4", "packing-tight",
                                     "line-cluttered", "reach-corner"));
  EXPECT_EQ(domains::TaskNames("all").size(), 21u);  // 6 paper, 6 hard, 9 traps
  auto unknown = domains::LookupTask("stack");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().code, ErrorCode::kNotFound);
  EXPECT_THAT(unknown.error().message, HasSubstr("unknown task 'stack'"));
  EXPECT_THAT(unknown.error().message, HasSubstr("pyramid, line, packing, unstack"));
  EXPECT_FALSE(domains::TasksInSuite("easy"));
  EXPECT_EQ(domains::TasksInSuite("hard")->size(), 6u);
  EXPECT_EQ(domains::TasksInSuite("traps")->size(), 9u);
}

TEST(RegistryTest, BudgetsAndTwinOptionsFollowTheProtocol) {
  const auto* pyramid = domains::FindTask("pyramid");
  const auto* packing = domains::FindTask("packing");
  const auto* unstack = domains::FindTask("unstack");
  const auto* line = domains::FindTask("line");
  EXPECT_EQ(pyramid->budget.protocol_samples, 250);
  EXPECT_TRUE(pyramid->twin_options.stability_check);
  EXPECT_FALSE(line->twin_options.stability_check);
  EXPECT_EQ(line->budget.protocol_samples, 250);
  EXPECT_EQ(packing->budget.protocol_samples, 1000);
  EXPECT_EQ(unstack->budget.protocol_samples, 250);
  EXPECT_EQ(unstack->budget.paper_samples, 1000);
  EXPECT_EQ(unstack->goal, "Put the green block in the green bowl");
  EXPECT_EQ(unstack->budget.max_env_steps, 20);
}

TEST(SceneTest, DeterministicPerSeedAndDifferentAcrossSeeds) {
  for (const std::string& name : domains::TaskNames("all")) {
    const sim::Scene a = SceneOf(name, 7);
    const sim::Scene b = SceneOf(name, 7);
    const sim::Scene c = SceneOf(name, 8);
    EXPECT_TRUE(SamePoses(a, b)) << name;
    EXPECT_FALSE(SamePoses(a, c)) << name;
    EXPECT_EQ(BeliefText(a), BeliefText(b)) << name;
  }
}

TEST(SceneTest, LineHardObjectsInProtocolOrder) {
  const sim::Scene s = SceneOf("line", 1);
  const std::vector<std::pair<std::string, ObjectKind>> expected = {
      {"green", ObjectKind::kBowl},   {"blue", ObjectKind::kBowl},   {"red", ObjectKind::kBowl},
      {"yellow", ObjectKind::kBlock}, {"green", ObjectKind::kBlock}, {"blue", ObjectKind::kBlock},
      {"red", ObjectKind::kBlock},    {"green", ObjectKind::kBlock}, {"blue", ObjectKind::kBlock}};
  ASSERT_EQ(s.objects.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(s.objects[i].name, "object_" + std::to_string(i));
    EXPECT_EQ(s.objects[i].color, expected[i].first);
    EXPECT_EQ(s.objects[i].kind, expected[i].second);
    EXPECT_EQ(s.objects[i].rgba, *ColorRgba(expected[i].first));
    EXPECT_DOUBLE_EQ(s.objects[i].pose.position.z(),
                     expected[i].second == ObjectKind::kBowl ? 0.03 : 0.02);
  }
  EXPECT_TRUE(SamePoses(s, SceneOf("pyramid", 1)));  // the same LineHard scene
}

TEST(SceneTest, SpreadSpacingAndSpawnRegionHoldOverManySeeds) {
  for (const char* task : {"line", "packing"}) {
    for (std::uint64_t seed = 1; seed <= 300; ++seed) {
      const sim::Scene s = SceneOf(task, seed);
      for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const Vec3& p = s.objects[i].pose.position;
        EXPECT_GE(p.x(), kSpawnXMin);
        EXPECT_LE(p.x(), kSpawnXMax);
        EXPECT_GE(p.y(), kSpawnYMin);
        EXPECT_LE(p.y(), kSpawnYMax);
        for (std::size_t j = 0; j < i; ++j) {
          const Vec3& q = s.objects[j].pose.position;
          ASSERT_GE(std::hypot(p.x() - q.x(), p.y() - q.y()), kSpreadSpacing)
              << task << " seed " << seed << " " << s.objects[i].name << "-" << s.objects[j].name;
        }
      }
    }
  }
}

TEST(SceneTest, PackingHasFiveRedBlocksAndTheSquare) {
  const sim::Scene s = SceneOf("packing", 4);
  ASSERT_EQ(s.objects.size(), 5u);
  for (const auto& o : s.objects) {
    EXPECT_EQ(o.color, "red");
    EXPECT_EQ(o.kind, ObjectKind::kBlock);
  }
  const sim::Fixture* square = FindPackingSquare(s);
  ASSERT_NE(square, nullptr);
  EXPECT_DOUBLE_EQ(square->half_extents.x(), 0.08);
  EXPECT_DOUBLE_EQ(square->half_extents.z(), 0.0015);
  EXPECT_EQ(square->pose.position, Vec3(0.0, -0.5, 0.0));
}

// Returns the objects directly on top of `o` (same xy, one level up).
int BlocksAbove(const sim::Scene& s, const sim::SceneObject& o) {
  int n = 0;
  for (const auto& other : s.objects) {
    const Vec3 d = other.pose.position - o.pose.position;
    if (other.kind == ObjectKind::kBlock && std::hypot(d.x(), d.y()) < 1e-9 && d.z() > 0.01) ++n;
  }
  return n;
}

TEST(SceneTest, UnstackGreenBlockIsAlwaysBuriedAndStacksAreAtMostThree) {
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    const sim::Scene s = SceneOf("unstack", seed);
    ASSERT_EQ(s.objects.size(), 7u);
    int greens = 0;
    for (const auto& o : s.objects) {
      if (o.kind == ObjectKind::kBlock) {
        EXPECT_LE(o.pose.position.z(), 0.10 + 1e-12) << "seed " << seed;
        if (o.color == "green") {
          ++greens;
          EXPECT_GE(BlocksAbove(s, o), 1)
              << "seed " << seed << ": green " << o.name << " uncovered";
        }
      } else {
        EXPECT_EQ(o.color, "green");
        EXPECT_DOUBLE_EQ(o.pose.position.z(), 0.03);
      }
    }
    EXPECT_EQ(greens, 1) << "seed " << seed;
  }
}

TEST(SceneTest, UnstackStackSitesAreSpacedInXy) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const sim::Scene s = SceneOf("unstack", seed);
    for (const auto& a : s.objects) {
      for (const auto& b : s.objects) {
        const double d = std::hypot(a.pose.position.x() - b.pose.position.x(),
                                    a.pose.position.y() - b.pose.position.y());
        EXPECT_TRUE(d < 1e-9 || d > kStackSpacing) << "seed " << seed << " " << a.name << b.name;
      }
    }
  }
}

TEST(SceneTest, HardScenesFollowTheirRules) {
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const sim::Scene deep = SceneOf("unstack-deep", seed);
    int buried = -1;
    for (const auto& o : deep.objects) {
      if (o.kind == ObjectKind::kBlock && o.color == "green") buried = BlocksAbove(deep, o);
    }
    EXPECT_EQ(buried, 3) << "seed " << seed;

    const sim::Scene tower = SceneOf("tower-4", seed);
    int stacked = 0;
    for (const auto& o : tower.objects) {
      if (o.kind == ObjectKind::kBlock && std::abs(o.pose.position.z() - 0.06) < 1e-9) ++stacked;
    }
    EXPECT_EQ(stacked, 1) << "seed " << seed;

    const sim::Scene tight = SceneOf("packing-tight", seed);
    ASSERT_EQ(tight.objects.size(), 9u);
    ASSERT_NE(FindPackingSquare(tight), nullptr);
    EXPECT_DOUBLE_EQ(FindPackingSquare(tight)->half_extents.x(), 0.07);
    for (const auto& o : tight.objects) {
      const Vec3& p = o.pose.position;
      EXPECT_TRUE(std::abs(p.x()) > 0.09 || std::abs(p.y() + 0.5) > 0.09) << "seed " << seed;
    }

    const sim::Scene line = SceneOf("line-cluttered", seed);
    int on_line_blocks = 0;
    int on_line_bowls = 0;
    for (const auto& o : line.objects) {
      const bool on = std::abs(o.pose.position.y() + 0.5) <= 0.01;
      if (on) (o.kind == ObjectKind::kBlock ? on_line_blocks : on_line_bowls)++;
    }
    EXPECT_EQ(on_line_blocks, 2) << "seed " << seed;
    EXPECT_EQ(on_line_bowls, 1) << "seed " << seed;

    const sim::Scene corner = SceneOf("reach-corner", seed);
    for (const auto& o : corner.objects) {
      if (o.kind == ObjectKind::kBlock && o.color == "green") {
        EXPECT_GT(o.pose.position.x(), 0.05);
      }
    }
  }
}

TEST(BeliefTextTest, PyRound2MatchesPythonStrRound) {
  EXPECT_EQ(PyRound2(0.02), "0.02");
  EXPECT_EQ(PyRound2(0.1), "0.1");
  EXPECT_EQ(PyRound2(0.0), "0.0");
  EXPECT_EQ(PyRound2(-0.001), "-0.0");
  EXPECT_EQ(PyRound2(1.0), "1.0");
  EXPECT_EQ(PyRound2(-0.456), "-0.46");
  EXPECT_EQ(PyRound2(0.125), "0.12");  // exact tie, half to even
  EXPECT_EQ(PyRound2(0.375), "0.38");  // exact tie, half to even
  EXPECT_EQ(PyRound2(2.675), "2.67");  // the binary value is below the tie
  EXPECT_EQ(PyRound2(3.14159), "3.14");
  EXPECT_EQ(PyRound2(-1.5708), "-1.57");
  EXPECT_EQ(PyRound2(100.0), "100.0");
  EXPECT_EQ(PyRound2(0.999), "1.0");
}

TEST(BeliefTextTest, FixedSceneMatchesTheProtocolFormat) {
  sim::Scene s;
  s.objects.push_back(MakeObject(0, {"yellow", ObjectKind::kBlock}, 0.123, -0.456, 0.02));
  s.objects.push_back(MakeObject(1, {"green", ObjectKind::kBowl}, -0.1, -0.7049, 0.03));
  sim::SceneObject turned = MakeObject(2, {"blue", ObjectKind::kBlock}, 0.0, -0.3, 0.06);
  turned.pose.orientation = QuatFromEuler(0.0, 0.0, 1.5708);
  s.objects.push_back(turned);
  s.fixtures.push_back({"packing_square", Pose::Identity(), Vec3(0.08, 0.08, 0.0015)});
  const std::string expected =
      std::string("RavenBelief({") +
      "\"object_0\": RavenObject(category=\"block\", color=\"yellow\", pose=[0.12, -0.46, "
      "0.02, 0.0, 0.0, 0.0]), " +
      "\"object_1\": RavenObject(category=\"bowl\", color=\"green\", pose=[-0.1, -0.7, 0.03, "
      "0.0, 0.0, 0.0]), " +
      "\"object_2\": RavenObject(category=\"block\", color=\"blue\", pose=[0.0, -0.3, 0.06, "
      "0.0, 0.0, 1.57])" +
      "})";
  EXPECT_EQ(BeliefText(s), expected);
}

TEST(SceneJsonTest, RoundTripKeepsEveryField) {
  for (const char* task : {"packing", "unstack", "packing-tight"}) {
    const sim::Scene s = SceneOf(task, 5);
    const std::string text = domains::SceneToJson(s).dump(2);
    auto j = ParseJson(text, "mem.json");
    ASSERT_TRUE(j);
    auto back = domains::SceneFromJson(*j, "mem.json");
    ASSERT_TRUE(back) << back.error().ToString();
    ASSERT_EQ(back->objects.size(), s.objects.size());
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      EXPECT_EQ(back->objects[i].name, s.objects[i].name);
      EXPECT_EQ(back->objects[i].kind, s.objects[i].kind);
      EXPECT_EQ(back->objects[i].color, s.objects[i].color);
      EXPECT_EQ(back->objects[i].rgba, s.objects[i].rgba);
      EXPECT_EQ(back->objects[i].pose.position, s.objects[i].pose.position);
      EXPECT_LT(AngleBetween(back->objects[i].pose.orientation, s.objects[i].pose.orientation),
                1e-12);
    }
    ASSERT_EQ(back->fixtures.size(), s.fixtures.size());
    for (std::size_t i = 0; i < s.fixtures.size(); ++i) {
      EXPECT_EQ(back->fixtures[i].name, s.fixtures[i].name);
      EXPECT_EQ(back->fixtures[i].half_extents, s.fixtures[i].half_extents);
      EXPECT_EQ(back->fixtures[i].pose.position, s.fixtures[i].pose.position);
      EXPECT_EQ(back->fixtures[i].collides, s.fixtures[i].collides);
    }
    EXPECT_EQ(BeliefText(*back), BeliefText(s));
  }
}

TEST(SceneJsonTest, BadFilesGiveLocatedErrors) {
  auto load = [](const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / "ifl_scene_test.json";
    std::ofstream(path) << text;
    auto r = domains::LoadSceneFile(path);
    std::filesystem::remove(path);
    EXPECT_FALSE(r.has_value());
    return r ? std::string() : r.error().ToString();
  };
  const std::string tmp = (std::filesystem::temp_directory_path() / "ifl_scene_test.json").string();
  EXPECT_THAT(load("{\"objects\": [\n  {\"name\": 1,,}]}"), HasSubstr(tmp + ":2:"));
  EXPECT_THAT(load(R"({"objects": [{"name": "a", "category": "block", "color": "red",
                  "pose": [0, 0, 0.02]}]})"),
              HasSubstr(tmp + ":objects[0].pose: expected an array of 6 numbers"));
  EXPECT_THAT(load(R"({"objects": [{"name": "a", "category": "cup", "color": "red",
                  "pose": [0, 0, 0.02, 0, 0, 0]}]})"),
              HasSubstr("objects[0].category: unknown category 'cup'"));
  EXPECT_THAT(load(R"({"objects": [{"name": "a", "category": "block", "color": "mauve",
                  "pose": [0, 0, 0.02, 0, 0, 0]}]})"),
              HasSubstr("objects[0].color: unknown colour 'mauve'"));
  EXPECT_THAT(load(R"({"objects": [
      {"name": "a", "category": "block", "color": "red", "pose": [0, 0, 0.02, 0, 0, 0]},
      {"name": "a", "category": "block", "color": "red", "pose": [0, 0, 0.06, 0, 0, "x"]}]})"),
              HasSubstr("objects[1].pose[5]: expected a number"));
  EXPECT_THAT(load(R"({"objects": [
      {"name": "a", "category": "block", "color": "red", "pose": [0, 0, 0.02, 0, 0, 0]},
      {"name": "a", "category": "block", "color": "red", "pose": [0, 0, 0.06, 0, 0, 0]}]})"),
              HasSubstr("objects[1].name: duplicate object name 'a'"));
  EXPECT_THAT(load(R"([1, 2])"), HasSubstr("expected a JSON object"));
}

}  // namespace
}  // namespace ifl::blocks
