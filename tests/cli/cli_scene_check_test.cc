// End-to-end tests of `instructflow scene` and `instructflow check`: the built binary is run
// as a user would, and its exit code, stdout and stderr are checked.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_runner.h"
#include "core/json.h"
#include "domains/blocks/belief_text.h"
#include "domains/task_catalog.h"
#include "domains/task_registry.h"

namespace ifl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

using testing_support::ExpectOneLineError;
using testing_support::RunResult;

fs::path TempDir() { return testing_support::ScratchDir("cli_test"); }

fs::path WriteTemp(const std::string& name, const std::string& text) {
  const fs::path p = TempDir() / name;
  std::ofstream(p) << text;
  return p;
}

RunResult RunCli(const std::string& args) { return testing_support::RunCli(args, TempDir()); }

TEST(CliSceneTest, PrintsTheBeliefTextOfTheGeneratedScene) {
  const RunResult r = RunCli("scene --task unstack --seed 3");
  ASSERT_EQ(r.code, 0) << r.err;
  auto scene = domains::FindTask("unstack")->SceneForSeed(3);
  ASSERT_TRUE(scene);
  EXPECT_EQ(r.out, blocks::BeliefText(*scene) + "\n");
}

TEST(CliSceneTest, JsonOutputLoadsBackWithScene) {
  const RunResult json = RunCli("scene --task packing --seed 2 --json");
  ASSERT_EQ(json.code, 0) << json.err;
  const fs::path file = WriteTemp("scene.json", json.out);
  const RunResult loaded = RunCli("scene --scene " + file.string());
  ASSERT_EQ(loaded.code, 0) << loaded.err;
  EXPECT_EQ(loaded.out, RunCli("scene --task packing --seed 2").out);
}

TEST(CliSceneTest, UnknownTaskListsTheValidNames) {
  const RunResult r = RunCli("scene --task stack --seed 1");
  ExpectOneLineError(r, "unknown task 'stack'");
  EXPECT_THAT(r.err, HasSubstr("pyramid, line, packing, unstack, ycb-packing, ycb-stacking, unstack-deep"));
  ExpectOneLineError(
      RunCli("check --task stack --seed 1 --plan tests/data/plans/pyramid_seed1.json"),
      "unknown task 'stack'");
}

TEST(CliSceneTest, NoTaskAndNoSceneIsAnError) {
  ExpectOneLineError(RunCli("scene"), "give --task NAME");
}

TEST(CliSceneTest, BadSceneFileIsLocated) {
  const fs::path file = WriteTemp("bad_scene.json", "{\"objects\": [\n  {\"name\": \"a\",}\n]}");
  ExpectOneLineError(RunCli("scene --scene " + file.string()), file.string() + ":2:");
}

TEST(CliCheckTest, MalformedPlanFileIsLocated) {
  const fs::path file =
      WriteTemp("bad_plan.json", "[\n  {\"name\": \"pick\", \"params\": [0.1,, 0]}\n]");
  ExpectOneLineError(RunCli("check --task pyramid --seed 1 --plan " + file.string()),
                     file.string() + ":2:");
  const fs::path shape =
      WriteTemp("shape_plan.json", R"([{"name": "pick", "params": [0, -0.5, 0.02]},
      {"name": "place"}])");
  ExpectOneLineError(RunCli("check --task pyramid --seed 1 --plan " + shape.string()),
                     shape.string() + "[1]: missing array field 'params'");
  ExpectOneLineError(RunCli("check --task pyramid --seed 1 --plan /nonexistent/plan.json"),
                     "/nonexistent/plan.json");
}

TEST(CliCheckTest, WrongArityNamesTheAction) {
  const fs::path file =
      WriteTemp("arity_plan.json", R"([{"name": "pick", "params": [0, -0.5, 0.02]},
      {"name": "place", "params": [0, -0.5]}])");
  ExpectOneLineError(RunCli("check --task line --seed 1 --plan " + file.string()),
                     file.string() + "[1]: place takes 3 numbers [x, y, z], got 2 parameters");
  const fs::path skill =
      WriteTemp("skill_plan.json", R"([{"name": "push", "params": [0, -0.5, 0.02]}])");
  ExpectOneLineError(RunCli("check --task line --seed 1 --plan " + skill.string()),
                     "[0]: unknown action 'push' (blocks skills: pick, place)");
}

TEST(CliCheckTest, MissingPlanOptionIsAnError) {
  const RunResult r = RunCli("check --task line --seed 1");
  EXPECT_NE(r.code, 0);
  EXPECT_THAT(r.err, HasSubstr("--plan"));
}

// The hand-written fixtures in tests/data/plans/ prove each task is solvable in the twin.
class CliCheckFixtureTest : public ::testing::TestWithParam<std::string> {};

TEST_P(CliCheckFixtureTest, HandWrittenPlanIsFeasibleAndMeetsTheGoal) {
  const std::string task = GetParam();
  const RunResult r =
      RunCli("check --task " + task + " --seed 1 --plan tests/data/plans/" + task + "_seed1.json");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("Twin: 0 violations"));
  EXPECT_THAT(r.out, HasSubstr("Goal (" + task + "): met: "));
  EXPECT_THAT(r.out, HasSubstr("Verdict: feasible, goal met\n"));
  EXPECT_EQ(r.err, "");
}

INSTANTIATE_TEST_SUITE_P(PaperTasks, CliCheckFixtureTest,
                         ::testing::Values("pyramid", "line", "packing", "unstack"));
INSTANTIATE_TEST_SUITE_P(DrawingTasks, CliCheckFixtureTest,
                         ::testing::Values("star", "arrow", "letters", "enclosed"));
INSTANTIATE_TEST_SUITE_P(HardTasks, CliCheckFixtureTest,
                         ::testing::Values("unstack-deep", "pyramid-6", "tower-4", "packing-tight",
                                           "line-cluttered", "reach-corner"));

TEST(CliCheckTest, BuriedPickReportsTheCoveringBlockAndFails) {
  // Unstack seed 1: the green block object_1 lies under the orange block object_5.
  const fs::path file = WriteTemp("buried_plan.json", R"([
      {"name": "pick", "params": [-0.1716, -0.5475, 0.06]},
      {"name": "place", "params": [0.0207, -0.327, 0.04]}])");
  const RunResult r = RunCli("check --task unstack --seed 1 --plan " + file.string());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Step 0, Action pick, Violation: [Twin] Collision detected "
                               "between object_5 object"));
  EXPECT_THAT(r.out, HasSubstr("Goal (unstack): "));
  EXPECT_THAT(r.out, HasSubstr("Verdict: infeasible: 1 twin violation\n"));
}

// Drawing goes through the domain-neutral TaskInstance.
TEST(CliDrawingTest, SceneTextAndJsonOfAStarScene) {
  const RunResult r = RunCli("scene --task star --seed 1");
  ASSERT_EQ(r.code, 0) << r.err;
  auto instance = domains::MakeInstance("star", 1);
  ASSERT_TRUE(instance);
  EXPECT_EQ(r.out, (*instance)->StateText() + "\n");
  EXPECT_THAT(r.out, StartsWith("TurtleState(obstacles=[Obstacle(name=\"obstacle_0\", x_pos="));
  // The four drawing tasks share a layout per seed.
  EXPECT_EQ(RunCli("scene --task enclosed --seed 1").out, r.out);
  EXPECT_NE(RunCli("scene --task star --seed 2").out, r.out);

  const RunResult json = RunCli("scene --task star --seed 1 --json");
  ASSERT_EQ(json.code, 0) << json.err;
  EXPECT_THAT(json.out, HasSubstr("\"domain\": \"drawing\""));
  const fs::path file = WriteTemp("star_scene.json", json.out);
  // Loaded with or without --task, it prints the same TurtleState.
  EXPECT_EQ(RunCli("scene --scene " + file.string()).out, r.out);
  EXPECT_EQ(RunCli("scene --task star --scene " + file.string()).out, r.out);
}

TEST(CliDrawingTest, BadDrawingSceneIsLocated) {
  const fs::path file = WriteTemp(
      "bad_drawing.json",
      R"({"domain": "drawing", "obstacles": [{"name": "o", "x_pos": 1, "y_pos": 2, "radius": -1, "color": "red"}]})");
  ExpectOneLineError(RunCli("check --task star --scene " + file.string() +
                            " --plan tests/data/plans/star_seed1.json"),
                     "obstacles[0].radius");
}

TEST(CliDrawingTest, StarFixtureIsFeasibleAndMeetsTheGoal) {
  const RunResult r = RunCli("check --task star --seed 1 --plan tests/data/plans/star_seed1.json");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("Twin: 0 violations in 5 steps"));
  EXPECT_THAT(r.out, HasSubstr("Goal (star): met: "));
  EXPECT_THAT(r.out, HasSubstr("Verdict: feasible, goal met\n"));
  // The same lines are not an arrow.
  const RunResult arrow =
      RunCli("check --task arrow --seed 1 --plan tests/data/plans/star_seed1.json");
  EXPECT_EQ(arrow.code, 1);
  EXPECT_THAT(arrow.out, HasSubstr("Goal (arrow): not met: "));
  EXPECT_THAT(arrow.out, HasSubstr("Verdict: feasible, goal not met\n"));
}

TEST(CliDrawingTest, LineThroughAnObstacleNamesItAndFails) {
  auto instance = domains::MakeInstance("star", 1);
  ASSERT_TRUE(instance);
  const Json scene = Json::parse((*instance)->SceneJson().dump());
  const Json& o = scene["obstacles"][0];
  const double x = o["x_pos"].get<double>();
  const double y = o["y_pos"].get<double>();
  const fs::path file = WriteTemp(
      "through.json", fmt::format(R"([{{"name": "draw_line", "params": [{}, {}, {}, {}]}}])",
                                  x - 1.0, y, x + 1.0, y));
  const RunResult r = RunCli("check --task star --seed 1 --plan " + file.string());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_THAT(
      r.out,
      HasSubstr("Step 0, Action draw_line, Violation: " + o["name"].get<std::string>() + "\n"));
  EXPECT_THAT(r.out, HasSubstr("Verdict: infeasible: 1 twin violation\n"));
}

TEST(CliDrawingTest, BlocksSkillInADrawingPlanIsAnError) {
  const fs::path file =
      WriteTemp("pick_on_canvas.json", R"([{"name": "pick", "params": [0, -0.5, 0.02]}])");
  const RunResult r = RunCli("check --task letters --seed 1 --plan " + file.string());
  EXPECT_EQ(r.code, 2);
  ExpectOneLineError(r, file.string() + "[0]");
}

}  // namespace
}  // namespace ifl
