// End-to-end tests of `instructflow solve`: the built binary runs CCSP with the real Python
// runtime and twin on a catalog task (blocks and drawing); exit code, stdout and stderr are
// checked.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "cli_runner.h"
#include "core/json.h"

namespace ifl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

using testing_support::ExpectOneLineError;
using testing_support::RunResult;

fs::path CliSolveTempDir() { return testing_support::ScratchDir("cli_solve"); }

std::string Program(const std::string& name) {
  return (fs::path(IFL_SOURCE_DIR) / "tests" / "data" / "programs" / name).string();
}

RunResult CliSolveRunCli(const std::string& args) {
  return testing_support::RunCli(args, CliSolveTempDir());
}

TEST(CliSolveTest, FindsExecutesAndChecksTheFigure5Plan) {
  const RunResult r = CliSolveRunCli("solve --task unstack --seed 0 --budget 200 --program " +
                                     Program("unstack_clear_then_place.py"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("CCSP: feasible plan at sample "));
  EXPECT_THAT(r.out, HasSubstr("  x_clear1 = "));
  EXPECT_THAT(r.out, HasSubstr("  0. pick("));
  EXPECT_THAT(r.out, HasSubstr("grounding "));
  EXPECT_THAT(r.out, HasSubstr("Goal (unstack): met: "));
  EXPECT_THAT(r.err, HasSubstr("samples, "));  // the progress bar
}

TEST(CliSolveTest, InfeasibleProgramPrintsFeedbackAndModes) {
  const RunResult r =
      CliSolveRunCli("solve --task unstack --seed 0 --budget 12 --top-k 1 --program " +
                     Program("unstack_pick_buried.py"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("CCSP: no feasible plan in 12 samples"));
  EXPECT_THAT(r.out, HasSubstr("12 occurrences: Step 0, Action pick, Violation: [Twin] Collision "
                               "detected between object_"));
  EXPECT_THAT(r.out, HasSubstr("Modes:\n    1. 12 x Step 0, Action pick"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("Goal (")));
}

TEST(CliSolveTest, JsonIsTheSameForOneAndTwoThreadsExceptTiming) {
  auto run = [](int threads) {
    const RunResult r = CliSolveRunCli(
        "solve --task unstack --seed 0 --budget 16 --quiet --json --threads " +
        std::to_string(threads) + " --program " + Program("unstack_raises_sometimes.py"));
    EXPECT_NE(r.code, 2) << r.err;
    EXPECT_EQ(r.err, "");
    auto j = ParseJson(r.out, "stdout");
    EXPECT_TRUE(j.has_value()) << r.out;
    Json out = j ? *j : Json();
    if (out.contains("ccsp")) out["ccsp"].erase("timing");
    return out;
  };
  const Json one = run(1);
  const Json two = run(2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one["task"], "unstack");
}

TEST(CliSolveTest, BadInputIsAOneLineError) {
  ExpectOneLineError(
      CliSolveRunCli("solve --task nosuch --program " + Program("unstack_pick_buried.py")),
      "nosuch");
  const fs::path bad = CliSolveTempDir() / "bad.py";
  std::ofstream(bad) << "def gen_plan(initial, x):\n    return [\n";
  ExpectOneLineError(CliSolveRunCli("solve --task unstack --program " + bad.string()), "bad.py");
  ExpectOneLineError(CliSolveRunCli("solve --task unstack --program /nonexistent/prog.py"),
                     "/nonexistent/prog.py");
}

// --sampler guided with an interval --constraint: the plan found keeps to the interval (the
// program samples x_offset over the whole bowl); refused: an unknown sampler, a constraint
// without a guided sampler, a constraint that does not parse (located).
TEST(CliSolveTest, TheGuidedSamplerKeepsToAnIntervalConstraint) {
  const RunResult r = CliSolveRunCli(
      "solve --task unstack --seed 0 --budget 200 --quiet --json --sampler guided "
      "--constraint 'x_offset ∈ [0.004, 0.006]' --program " +
      Program("unstack_clear_then_place.py"));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const Json j = Json::parse(r.out);
  const Json& ccsp = j.at("ccsp");
  ASSERT_TRUE(ccsp.at("feasible").get<bool>()) << r.out;
  bool seen = false;
  for (std::size_t i = 0; i < ccsp.at("parameters").size(); ++i) {
    if (ccsp.at("parameters")[i].at("name") != "x_offset") continue;
    const double x = ccsp.at("values")[i].get<double>();
    EXPECT_GE(x, 0.004);
    EXPECT_LE(x, 0.006);
    seen = true;
  }
  EXPECT_TRUE(seen) << r.out;

  const std::string program = " --program " + Program("unstack_clear_then_place.py");
  ExpectOneLineError(CliSolveRunCli("solve --task unstack --sampler annealing" + program),
                     "--sampler: unknown sampler");
  ExpectOneLineError(CliSolveRunCli("solve --task unstack --constraint 'x_offset > 0'" + program),
                     "--constraint: only with --sampler guided or cem");
  ExpectOneLineError(
      CliSolveRunCli("solve --task unstack --sampler cem --constraint 'x_offset ∈ [0.1'" + program),
      "--constraint[0]:1:");
}

// The drawing domain: the default budget is the paper's 10000, the plan is a star of draw_line
// actions, and its execution on the canvas passes the star check.
TEST(CliSolveTest, DrawingStarIsFoundExecutedAndChecked) {
  const RunResult r =
      CliSolveRunCli("solve --task star --seed 1 --program " + Program("star_free.py"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("Task star seed 1: 4 parameters, budget 10000, 1 thread\n"));
  EXPECT_THAT(r.out, HasSubstr("CCSP: feasible plan at sample "));
  EXPECT_THAT(r.out, HasSubstr("  rotation = "));
  EXPECT_THAT(r.out, HasSubstr("  4. draw_line(["));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("  5. ")));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("Execution step")));
  EXPECT_THAT(r.out, HasSubstr("Goal (star): met: "));
}

// Drawing plans are sampled in the embodied (UR5e) twin unless --planar is given, and the
// JSON says which; on a reachable canvas the embodied twin rejects what the planar twin
// rejects, so the JSON is otherwise the same, for 1 and 2 threads.
TEST(CliSolveTest, DrawingDefaultsToTheEmbodiedTwinAndPlanarGivesTheSameJson) {
  auto run = [](const std::string& extra) {
    const RunResult r = CliSolveRunCli("solve --task star --seed 2 --budget 150 --quiet --json " +
                                       extra + " --program " + Program("star_free.py"));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    auto j = ParseJson(r.out, "stdout");
    EXPECT_TRUE(j.has_value()) << r.out;
    Json out = j ? *j : Json();
    if (out.contains("ccsp")) out["ccsp"].erase("timing");
    return out;
  };
  Json embodied = run("");
  EXPECT_EQ(embodied["task"], "star");
  EXPECT_EQ(embodied["domain"], "drawing");
  EXPECT_EQ(embodied["twin"], "embodied");
  EXPECT_EQ(embodied["execution"]["goal_met"], true);
  EXPECT_EQ(embodied["execution"]["violations"], 0);
  EXPECT_EQ(embodied["execution"]["executed_actions"], 5);
  EXPECT_EQ(embodied["ccsp"]["budget"], 150);
  Json planar = run("--planar");
  EXPECT_EQ(planar["twin"], "planar");
  EXPECT_EQ(run("--planar --threads 2"), planar);
  planar.erase("twin");
  embodied.erase("twin");
  EXPECT_EQ(embodied, planar);
  // The text output names the twin too.
  const RunResult text = CliSolveRunCli(
      "solve --task star --seed 2 --budget 150 --quiet --program " + Program("star_free.py"));
  EXPECT_THAT(text.out, HasSubstr("\nDrawing twin: embodied (UR5e holding the pen)\n"));
}

// A scene file whose two obstacles leave no room for the sliding star: no plan, and the
// feedback lines are the drawing twin's modes.
TEST(CliSolveTest, DrawingSceneFileWithNoRoomPrintsTheObstacleModes) {
  const fs::path scene = CliSolveTempDir() / "closed_gap.json";
  std::ofstream(scene) << R"({"domain": "drawing", "obstacles": [
      {"name": "obstacle_0", "x_pos": 25, "y_pos": 56.18, "radius": 5, "color": "blue"},
      {"name": "obstacle_1", "x_pos": 75, "y_pos": 56.18, "radius": 5, "color": "red"}]})";
  const RunResult r = CliSolveRunCli("solve --task star --scene " + scene.string() +
                                     " --budget 200 --program " + Program("star_slide.py"));
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("CCSP: no feasible plan in 200 samples\nFeedback:\n"));
  const std::string feedback = r.out.substr(r.out.find("Feedback:\n") + 10);
  std::istringstream lines(feedback.substr(0, feedback.find("\nModes:")));
  const std::regex line_re(
      "[0-9]+ occurrences: Step [0-4], Action draw_line, Violation: (obstacle_[01]|[xy] "
      "coordinate (below environment minimum of 0|above environment maximum of 100))");
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    ++n;
    EXPECT_TRUE(std::regex_match(line, line_re)) << line;
  }
  EXPECT_EQ(n, 2);
  EXPECT_THAT(r.out, HasSubstr("Violation: obstacle_0"));
  EXPECT_THAT(r.out, HasSubstr("Violation: obstacle_1"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("Goal (")));
}

TEST(CliSolveTest, DrawingBadSceneFileIsAOneLineError) {
  const fs::path scene = CliSolveTempDir() / "bad_scene.json";
  std::ofstream(scene) << R"({"obstacles": [{"name": "o", "x_pos": 1, "y_pos": 2, "radius": -1,
      "color": "blue"}]})";
  ExpectOneLineError(CliSolveRunCli("solve --task star --scene " + scene.string() + " --program " +
                                    Program("star_free.py")),
                     "radius");
}

// YCB through the same command: the instance's YCB program API (GraspSampler(object) drawn by
// the YCB simulator), the paper's budget of 1000, and the found plan executed with physics.
TEST(CliSolveTest, YcbStackingIsFoundExecutedAndChecked) {
  const RunResult r = CliSolveRunCli("solve --task ycb-stacking --seed 1 --program " +
                                     Program("ycb_stacking.fixture.py"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("Task ycb-stacking seed 1: 4 parameters, budget 1000, 1 thread\n"));
  EXPECT_THAT(r.out, HasSubstr("  grasp = ["));
  EXPECT_THAT(r.out, HasSubstr("  0. pick([\"object_"));
  EXPECT_THAT(r.out, HasSubstr("Goal (ycb-stacking): met: "));
}

}  // namespace
}  // namespace ifl
