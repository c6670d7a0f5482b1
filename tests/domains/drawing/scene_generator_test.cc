#include "domains/drawing/scene_generator.h"

#include <gtest/gtest.h>

#include <set>

#include "domains/drawing/canvas.h"

namespace ifl::drawing {
namespace {

TEST(SceneGeneratorTest, SameSeedSameScene) {
  Rng a(42), b(42), c(43);
  auto sa = GenerateScene(a);
  auto sb = GenerateScene(b);
  auto sc = GenerateScene(c);
  ASSERT_TRUE(sa && sb && sc);
  EXPECT_EQ(*sa, *sb);
  EXPECT_EQ(sa->ToString(), sb->ToString());
  EXPECT_NE(*sa, *sc);
}

TEST(SceneGeneratorTest, ManySeedsGiveValidLayouts) {
  std::set<std::string> colors;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    Rng rng = Rng::Derive({seed});
    auto s = GenerateScene(rng);
    ASSERT_TRUE(s) << s.error().ToString();
    ASSERT_EQ(s->obstacles.size(), 5u);
    EXPECT_TRUE(IsValidLayout(*s)) << "seed " << seed;
    for (std::size_t i = 0; i < s->obstacles.size(); ++i) {
      const Obstacle& o = s->obstacles[i];
      EXPECT_EQ(o.name, "obstacle_" + std::to_string(i));
      EXPECT_GE(o.radius, 4.0);
      EXPECT_LT(o.radius, 15.0);
      EXPECT_GT(o.x_pos - o.radius, kCanvasMin);
      EXPECT_LT(o.x_pos + o.radius, kCanvasMax);
      EXPECT_GT(o.y_pos - o.radius, kCanvasMin);
      EXPECT_LT(o.y_pos + o.radius, kCanvasMax);
      for (std::size_t k = 0; k < i; ++k) {
        EXPECT_GT(Distance(o.center(), s->obstacles[k].center()),
                  o.radius + s->obstacles[k].radius);
      }
      ASSERT_NE(FindObstacleColor(o.color), nullptr);
      colors.insert(o.color);
    }
    EXPECT_TRUE(s->drawn_lines.empty());
  }
  EXPECT_EQ(colors.size(), kObstacleColors.size());  // all nine colours occur
}

TEST(SceneGeneratorTest, IsValidLayoutRejectsTouchingAndEdgeCircles) {
  TurtleState s;
  s.obstacles.push_back({"a", 20, 20, 5, "red"});
  s.obstacles.push_back({"b", 30, 20, 5, "red"});  // touching at (25, 20)
  EXPECT_FALSE(IsValidLayout(s));
  s.obstacles[1].x_pos = 30.001;
  EXPECT_TRUE(IsValidLayout(s));
  s.obstacles.push_back({"c", 95, 50, 5, "red"});  // touches x = 100
  EXPECT_FALSE(IsValidLayout(s));
}

TEST(SceneGeneratorTest, RejectionLoopIsCapped) {
  Rng rng(1);
  // 40 circles of radius 14 cannot fit in the canvas
  auto s = GenerateScene(
      rng, {.num_obstacles = 40, .min_radius = 14, .max_radius = 14.5, .max_attempts = 5000});
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("in 5000 attempts"), std::string::npos);
  Rng rng2(1);
  EXPECT_FALSE(GenerateScene(rng2, {.num_obstacles = 5, .min_radius = 0}));
}

}  // namespace
}  // namespace ifl::drawing
