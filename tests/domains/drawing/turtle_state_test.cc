#include "domains/drawing/turtle_state.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

namespace ifl::drawing {
namespace {

using ::testing::HasSubstr;

TEST(PythonRound2Test, MatchesPythonStrOfRound) {
  // expected values are Python 3's str(round(v, 2))
  EXPECT_EQ(PythonRound2(84.4412), "84.44");
  EXPECT_EQ(PythonRound2(75.8), "75.8");
  EXPECT_EQ(PythonRound2(75.7999), "75.8");
  EXPECT_EQ(PythonRound2(4.0), "4.0");
  EXPECT_EQ(PythonRound2(100.0), "100.0");
  EXPECT_EQ(PythonRound2(0.125), "0.12");  // exact tie, to even
  EXPECT_EQ(PythonRound2(0.375), "0.38");
  EXPECT_EQ(PythonRound2(2.675), "2.67");  // 2.67499999... in binary
  EXPECT_EQ(PythonRound2(-0.001), "-0.0");
  EXPECT_EQ(PythonRound2(9.995), "9.99");  // 9.99499999...
  EXPECT_EQ(PythonRound2(14.999), "15.0");
}

TurtleState Example() {
  TurtleState s;
  s.obstacles.push_back({"obstacle_0", 84.4412, 75.8, 4.7949, "pink"});
  s.obstacles.push_back({"obstacle_1", 20.0, 33.339, 12.5, "blue"});
  return s;
}

TEST(TurtleStateTest, TextListsOnlyTheObstaclesInPythonForm) {
  TurtleState s = Example();
  s.drawn_lines.push_back({1, 2, 3, 4});
  const std::string expected =
      std::string("TurtleState(obstacles=[") +
      "Obstacle(name=\"obstacle_0\", x_pos=84.44, y_pos=75.8, radius=4.79, color=\"pink\"), " +
      "Obstacle(name=\"obstacle_1\", x_pos=20.0, y_pos=33.34, radius=12.5, color=\"blue\")])";
  EXPECT_EQ(s.ToString(), expected);
  EXPECT_EQ(TurtleState{}.ToString(), "TurtleState(obstacles=[])");
}

TEST(TurtleStateTest, JsonRoundTripsExactly) {
  TurtleState s = Example();
  s.drawn_lines.push_back({1.5, 2.25, 3.0, 4.125});
  const Json j = ToJson(s);
  EXPECT_EQ(j["domain"], "drawing");
  EXPECT_EQ(j["obstacles"][1]["radius"], 12.5);
  auto text = j.dump();
  auto parsed = ParseJson(text, "scene.json");
  ASSERT_TRUE(parsed);
  auto back = TurtleStateFromJson(*parsed, "scene.json");
  ASSERT_TRUE(back) << back.error().ToString();
  EXPECT_EQ(*back, s);
}

TEST(TurtleStateTest, LoadErrorsAreLocated) {
  Json j = ToJson(Example());
  {
    Json bad = j;
    bad["obstacles"][1]["radius"] = -3.0;
    auto r = TurtleStateFromJson(bad, "scene.json");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().ToString(), "scene.json.obstacles[1].radius: 'radius' must be positive");
  }
  {
    Json bad = j;
    bad["obstacles"][0].erase("y_pos");
    auto r = TurtleStateFromJson(bad, "scene.json");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().ToString(), "scene.json.obstacles[0]: missing field 'y_pos'");
  }
  {
    Json bad = j;
    bad["obstacles"][0]["color"] = "magenta";
    auto r = TurtleStateFromJson(bad, "s");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().where, "s.obstacles[0].color");
    EXPECT_THAT(r.error().message, HasSubstr("unknown colour 'magenta'"));
  }
  {
    Json bad = j;
    bad["obstacles"][1]["name"] = "obstacle_0";
    auto r = TurtleStateFromJson(bad, "s");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().where, "s.obstacles[1].name");
  }
  {
    Json bad = j;
    bad["drawn_lines"] = Json::array({Json::array({1, 2, 3})});
    auto r = TurtleStateFromJson(bad, "s");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().where, "s.drawn_lines[0]");
  }
  {
    Json bad = j;
    bad["drawn_lines"] = Json::array({Json::array({1, 2, "x", 4})});
    auto r = TurtleStateFromJson(bad, "s");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().where, "s.drawn_lines[0][2]");
  }
  {
    Json bad = j;
    bad["domain"] = "blocks";
    EXPECT_FALSE(TurtleStateFromJson(bad, "s"));
    EXPECT_FALSE(TurtleStateFromJson(Json::array(), "s"));
  }
}

TEST(TurtleStateTest, LoadsFilesWithLocatedErrors) {
  const auto dir = std::filesystem::temp_directory_path() / "ifl_drawing_state_test";
  std::filesystem::create_directories(dir);
  const auto good = dir / "good.json";
  ASSERT_TRUE(WriteFileAtomic(good, ToJson(Example()).dump(2)));
  auto loaded = LoadTurtleState(good);
  ASSERT_TRUE(loaded) << loaded.error().ToString();
  EXPECT_EQ(*loaded, Example());
  const auto syntax = dir / "syntax.json";
  ASSERT_TRUE(WriteFileAtomic(syntax, "{\n  \"obstacles\": [,]\n}"));
  auto bad = LoadTurtleState(syntax);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().where, syntax.string() + ":2:17");
  const auto content = dir / "content.json";
  ASSERT_TRUE(WriteFileAtomic(content, R"({"obstacles": [{"name": "o", "x_pos": 1, "y_pos": 2,
      "radius": 3, "color": "grey"}]})"));
  bad = LoadTurtleState(content);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().where, content.string() + ".obstacles[0].color");
  EXPECT_FALSE(LoadTurtleState(dir / "missing.json"));
  std::filesystem::remove_all(dir);
}

TEST(TurtleStateTest, LargestAndFind) {
  const TurtleState s = Example();
  ASSERT_NE(s.Largest(), nullptr);
  EXPECT_EQ(s.Largest()->name, "obstacle_1");
  EXPECT_EQ(s.Find("obstacle_0")->color, "pink");
  EXPECT_EQ(s.Find("obstacle_9"), nullptr);
  EXPECT_EQ(TurtleState{}.Largest(), nullptr);
}

}  // namespace
}  // namespace ifl::drawing
