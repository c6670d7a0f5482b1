// End-to-end tests of `instructflow solve`: the built binary runs CCSP with the real Python
// runtime and twin on a registry scene; exit code, stdout and stderr are checked.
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

namespace ifl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

using testing_support::ExpectOneLineError;
using testing_support::RunResult;

fs::path TempDir() { return testing_support::ScratchDir("cli_solve"); }

std::string Program(const std::string& name) {
  return (fs::path(IFL_SOURCE_DIR) / "tests" / "data" / "programs" / name).string();
}

RunResult RunCli(const std::string& args) { return testing_support::RunCli(args, TempDir()); }

TEST(CliSolveTest, FindsExecutesAndChecksTheFigure5Plan) {
  const RunResult r = RunCli("solve --task unstack --seed 0 --budget 200 --program " +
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
  const RunResult r = RunCli("solve --task unstack --seed 0 --budget 12 --top-k 1 --program " +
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
    const RunResult r =
        RunCli("solve --task unstack --seed 0 --budget 16 --quiet --json --threads " +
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
  ExpectOneLineError(RunCli("solve --task nosuch --program " + Program("unstack_pick_buried.py")),
                     "nosuch");
  const fs::path bad = TempDir() / "bad.py";
  std::ofstream(bad) << "def gen_plan(initial, x):\n    return [\n";
  ExpectOneLineError(RunCli("solve --task unstack --program " + bad.string()), "bad.py");
  ExpectOneLineError(RunCli("solve --task unstack --program /nonexistent/prog.py"),
                     "/nonexistent/prog.py");
}

}  // namespace
}  // namespace ifl
