// Arrange-YCB scenes: seeded, in their regions, contact-free, printable and loadable.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "domains/blocks/belief_text.h"
#include "domains/scene_json.h"
#include "domains/task_registry.h"
#include "domains/ycb/ycb_geometry.h"
#include "domains/ycb/ycb_goal_checks.h"
#include "domains/ycb/ycb_scenes.h"
#include "sim/twin.h"

namespace ifl::ycb {
namespace {

using sim::ObjectKind;
using ::testing::HasSubstr;

sim::Scene YcbSceneSceneOf(const std::string& task, std::uint64_t seed) {
  const auto* t = domains::FindTask(task);
  EXPECT_NE(t, nullptr) << task;
  auto s = t->SceneForSeed(seed);
  EXPECT_TRUE(s) << s.error().message;
  return *s;
}

TEST(YcbSceneTest, RegistryHasBothTasksWithProtocolBudgets) {
  const auto* packing = domains::FindTask("ycb-packing");
  const auto* stacking = domains::FindTask("ycb-stacking");
  ASSERT_TRUE(packing && stacking);
  EXPECT_EQ(packing->domain, "ycb");
  EXPECT_EQ(packing->suite, "paper");
  EXPECT_EQ(packing->budget.protocol_samples, 1000);
  EXPECT_EQ(stacking->budget.protocol_samples, 250);
  EXPECT_EQ(stacking->goal, "Stack any object on any other object");
  EXPECT_TRUE(packing->twin_options.stability_check);
  EXPECT_DOUBLE_EQ(packing->twin_options.drift_threshold, 0.1);
  EXPECT_FALSE(stacking->twin_options.palm_bar);
  Plan ok = {Action{"pick", {std::string("object_0"), Pose{}}},
             Action{"place", {std::string("object_0"), Pose{}, Pose{}}}};
  EXPECT_TRUE(packing->validate_plan(ok, "plan"));
  Plan bad = {Action{"pick", {0.1, -0.5, 0.02}}};
  auto st = packing->validate_plan(bad, "plan.json");
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().where, "plan.json[0]");
  bad = {Action{"place", {std::string("object_0"), Pose{}, 0.3}}};
  st = packing->validate_plan(bad, "plan.json");
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().where, "plan.json[0].params[2]");
}

TEST(YcbSceneTest, DeterministicPerSeedAndDifferentAcrossSeeds) {
  for (const std::string name : {"ycb-packing", "ycb-stacking"}) {
    const sim::Scene a = YcbSceneSceneOf(name, 3), b = YcbSceneSceneOf(name, 3),
                     c = YcbSceneSceneOf(name, 4);
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      EXPECT_EQ(a.objects[i].pose, b.objects[i].pose) << name;
    }
    EXPECT_NE(a.objects[0].pose.position, c.objects[0].pose.position) << name;
    EXPECT_EQ(blocks::BeliefText(a), blocks::BeliefText(b));
  }
}

TEST(YcbSceneTest, ObjectsCategoriesRegionsAndNoContacts) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const sim::Scene p = YcbSceneSceneOf("ycb-packing", seed);
    ASSERT_EQ(p.objects.size(), 3u);
    EXPECT_EQ(p.objects[0].kind, ObjectKind::kBanana);
    EXPECT_EQ(p.objects[0].color, "yellow");
    EXPECT_EQ(p.objects[1].kind, ObjectKind::kStrawberry);
    EXPECT_EQ(p.objects[2].kind, ObjectKind::kStrawberry);
    ASSERT_EQ(p.fixtures.size(), 1u);
    EXPECT_FALSE(p.fixtures[0].collides);
    EXPECT_DOUBLE_EQ(p.fixtures[0].half_extents.x(), 0.06);
    for (const auto& o : p.objects) {
      // Centred in 80 % of the table, with at most 10 % of the box overhanging it.
      const Aabb box = ObjectBox(o.kind, o.pose);
      const Vec3 mid = 0.5 * (box.lo + box.hi), ext = box.hi - box.lo;
      EXPECT_GE(mid.x(), -0.24 + 0.4 * ext.x() - 1e-9);
      EXPECT_LE(mid.x(), 0.24 - 0.4 * ext.x() + 1e-9);
      EXPECT_GE(mid.y(), -0.74 + 0.4 * ext.y() - 1e-9);
      EXPECT_LE(mid.y(), -0.26 - 0.4 * ext.y() + 1e-9);
      EXPECT_NEAR(LowestPoint(o.kind, o.pose), 0.0, 1e-9);
    }
    const sim::Scene s = YcbSceneSceneOf("ycb-stacking", seed);
    ASSERT_EQ(s.objects.size(), 6u);
    const std::vector<ObjectKind> order = {ObjectKind::kStrawberry, ObjectKind::kPottedMeatCan,
                                           ObjectKind::kApple,      ObjectKind::kPear,
                                           ObjectKind::kPowerDrill, ObjectKind::kBanana};
    for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(s.objects[i].kind, order[i]);
    // No contacts between objects, in MuJoCo's own collision detection.
    for (const sim::Scene* scene : {&p, &s}) {
      sim::WorldState st;
      for (const auto& o : scene->objects) st.objects.push_back({o.name, o.pose});
      auto settled = sim::SettleState(*scene, st, YcbTwinOptions(), 0.02);
      ASSERT_TRUE(settled);
      for (const auto& [a, b] : settled->contacts) EXPECT_EQ(a, "table") << a << " " << b;
    }
  }
}

TEST(YcbSceneTest, BeliefTextAndJsonRoundTrip) {
  const sim::Scene s = YcbSceneSceneOf("ycb-stacking", 5);
  const std::string text = blocks::BeliefText(s);
  EXPECT_THAT(text, HasSubstr("\"object_0\": RavenObject(category=\"strawberry\", color=\"red\", "
                              "pose=["));
  EXPECT_THAT(text, HasSubstr("RavenObject(category=\"potted_meat_can\", color=\"blue\""));
  EXPECT_THAT(text, HasSubstr("RavenObject(category=\"power_drill\", color=\"orange\""));
  // z is the resting height of the centroid, as in the protocol's prompt example (0.04 can).
  EXPECT_THAT(blocks::ObjectText(s.objects[1]), HasSubstr(", 0.04, 0.0, 0.0, "));
  const OrderedJson j = domains::SceneToJson(s);
  EXPECT_EQ(j["objects"][4]["category"], "power_drill");
  auto back = domains::SceneFromJson(Json::parse(j.dump()), "scene.json");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->objects.size(), s.objects.size());
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    EXPECT_EQ(back->objects[i].kind, s.objects[i].kind);
    EXPECT_LT((back->objects[i].pose.position - s.objects[i].pose.position).norm(), 1e-12);
    EXPECT_LT(AngleBetween(back->objects[i].pose.orientation, s.objects[i].pose.orientation), 1e-9);
  }
  // A loaded scene builds a twin.
  EXPECT_TRUE(sim::TwinModel::Build(*back, YcbTwinOptions()));
}

TEST(YcbSceneTest, ImpossibleRegionIsAnErrorNotAnEndlessLoop) {
  Rng rng(1);
  const Aabb tiny{Vec3(-0.05, -0.55, 0), Vec3(0.05, -0.45, 0)};
  auto r = GenerateYcbScene({{ObjectKind::kApple, "red"},
                             {ObjectKind::kApple, "red"},
                             {ObjectKind::kApple, "red"},
                             {ObjectKind::kApple, "red"}},
                            tiny, rng);
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().message, HasSubstr("1000 rounds"));
  auto too_big = GenerateYcbScene({{ObjectKind::kPowerDrill, "orange"}},
                                  Aabb{Vec3(0, -0.5, 0), Vec3(0.01, -0.49, 0)}, rng);
  ASSERT_FALSE(too_big);
  EXPECT_THAT(too_big.error().message, HasSubstr("does not fit"));
}

}  // namespace
}  // namespace ifl::ycb
