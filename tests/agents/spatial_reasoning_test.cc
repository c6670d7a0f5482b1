// Exact reasoning-node computations on constructed scenes: relations with distances, the
// clear set, stacks, and density values worked out by hand.
#include "agents/spatial_reasoning.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace ifl::agents {
namespace {

sim::Scene Constructed() {
  sim::Scene s;
  auto add = [&](std::string name, sim::ObjectKind kind, double x, double y, double z) {
    s.objects.push_back(
        {std::move(name), kind, "red", {1, 0, 0, 1}, Pose::FromXyzRpy(x, y, z, 0, 0, 0)});
  };
  add("object_0", sim::ObjectKind::kBlock, 0.0, -0.5, 0.02);
  add("object_1", sim::ObjectKind::kBlock, 0.0, -0.5, 0.06);   // on object_0
  add("object_2", sim::ObjectKind::kBlock, 0.01, -0.5, 0.10);  // on object_1, 1 cm off
  add("object_3", sim::ObjectKind::kBlock, 0.06, -0.5, 0.02);  // 2 cm gap to object_0
  add("object_4", sim::ObjectKind::kBlock, 0.2, -0.5, 0.02);   // alone
  add("object_5", sim::ObjectKind::kBowl, -0.2, -0.6, 0.03);
  add("object_6", sim::ObjectKind::kBlock, -0.19, -0.6, 0.035);  // in the bowl
  return s;
}

TEST(SpatialReasoning, RelationsOfAConstructedScene) {
  const SpatialRelations r = ComputeSpatialRelations(Constructed());
  ASSERT_EQ(r.relations.size(), 6u);
  EXPECT_EQ(r.relations[0].relation, "adjacent");
  EXPECT_EQ(r.relations[0].from, "object_0");
  EXPECT_EQ(r.relations[0].to, "object_3");
  EXPECT_NEAR(r.relations[0].gap, 0.02, 1e-12);
  EXPECT_NEAR(r.relations[0].distance, 0.06, 1e-12);
  EXPECT_EQ(r.relations[1],
            (SpatialRelation{"object_1", "object_0", "on", r.relations[1].distance, 0.0}));
  EXPECT_NEAR(r.relations[1].distance, 0.04, 1e-12);
  EXPECT_EQ(r.relations[2].relation, "under");
  EXPECT_EQ(r.relations[2].from, "object_0");
  EXPECT_EQ(r.relations[3].from, "object_2");
  EXPECT_EQ(r.relations[3].relation, "on");
  EXPECT_NEAR(r.relations[3].distance, std::sqrt(0.01 * 0.01 + 0.04 * 0.04), 1e-12);
  EXPECT_EQ(r.relations[5].relation, "inside");
  EXPECT_EQ(r.relations[5].from, "object_6");
  EXPECT_EQ(r.relations[5].to, "object_5");
  EXPECT_EQ(r.clear, (std::vector<std::string>{"object_2", "object_3", "object_4", "object_6"}));
  ASSERT_EQ(r.stacked_above.size(), 2u);
  EXPECT_EQ(r.stacked_above[0].first, "object_0");
  EXPECT_EQ(r.stacked_above[0].second, (std::vector<std::string>{"object_1", "object_2"}));
  EXPECT_EQ(r.stacked_above[1].second, (std::vector<std::string>{"object_2"}));
}

TEST(SpatialReasoning, OffsetTooLargeIsNotOnAndFarBlocksAreNotAdjacent) {
  sim::Scene s;
  s.objects.push_back(
      {"a", sim::ObjectKind::kBlock, "red", {}, Pose::FromXyzRpy(0, -0.5, 0.02, 0, 0, 0)});
  // 4.5 cm off in x: the footprints do not overlap, so b falls, it is not "on" a.
  s.objects.push_back(
      {"b", sim::ObjectKind::kBlock, "red", {}, Pose::FromXyzRpy(0.045, -0.5, 0.06, 0, 0, 0)});
  s.objects.push_back(
      {"c", sim::ObjectKind::kBlock, "red", {}, Pose::FromXyzRpy(0.09, -0.5, 0.02, 0, 0, 0)});
  const SpatialRelations r = ComputeSpatialRelations(s);
  EXPECT_TRUE(r.relations.empty());  // a-c gap 0.05 > 0.04; b is one level up
  EXPECT_EQ(r.clear.size(), 3u);
}

TEST(SpatialReasoning, DensityValuesWorkedOutByHand) {
  const auto d = ComputeObjectDensity(Constructed());
  ASSERT_EQ(d.size(), 7u);
  // object_4: nothing within 0.12 m; nearest object_3 at 0.14 m.
  EXPECT_EQ(d[4].density, 0.0);
  EXPECT_EQ(d[4].neighbours, 0);
  EXPECT_EQ(d[4].nearest, "object_3");
  EXPECT_NEAR(d[4].nearest_distance, 0.14, 1e-12);
  // object_3: object_0 and object_1 at 0.06 (weight 0.75 each), object_2 at 0.05 (0.875);
  // (0.75 + 0.75 + 0.875) / 4 = 0.59375.
  EXPECT_NEAR(d[3].density, 0.59375, 1e-12);
  EXPECT_EQ(d[3].neighbours, 3);
  EXPECT_EQ(d[3].nearest, "object_2");
  // object_0: object_1 straight above (xy 0 -> weight clamps to 1), object_2 (0.01 -> 1),
  // object_3 (0.06 -> 0.75): 2.75 / 4.
  EXPECT_NEAR(d[0].density, 0.6875, 1e-12);
}

TEST(SpatialReasoning, JsonAndTextForms) {
  const sim::Scene s = Constructed();
  const Json j = ToJson(ComputeSpatialRelations(s));
  ASSERT_TRUE(j.contains("spatial_relation_graph"));
  EXPECT_EQ(j["spatial_relation_graph"][0]["relation"], "adjacent");
  EXPECT_EQ(j["spatial_relation_graph"][0]["gap"], 0.02);
  EXPECT_EQ(j["stacked_above"]["object_0"][1], "object_2");
  const Json dj = ToJson(ComputeObjectDensity(s));
  EXPECT_NEAR(dj["object_density_map"]["object_3"].get<double>(), 0.5938, 1.01e-4);
  const std::string text = ToText(ComputeSpatialRelations(s));
  EXPECT_THAT(text, ::testing::HasSubstr("object_1 on object_0 (centres 0.040 m apart)"));
  EXPECT_THAT(text, ::testing::HasSubstr("object_0 is covered by object_1, object_2"));
  EXPECT_EQ(text.find("under"), std::string::npos);
}

}  // namespace
}  // namespace ifl::agents
