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

#include "core/json.h"

namespace ifl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

struct RunResult {
  int code = -1;
  std::string out;
  std::string err;
};

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path TempDir() {
  const fs::path dir = fs::temp_directory_path() / ("ifl_cli_solve_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string Program(const std::string& name) {
  return (fs::path(IFL_SOURCE_DIR) / "tests" / "data" / "programs" / name).string();
}

RunResult RunCli(const std::string& args) {
  const char* build = std::getenv("IFL_BUILD_DIR");
  EXPECT_NE(build, nullptr) << "IFL_BUILD_DIR is not set";
  const fs::path binary = fs::path(build ? build : "build") / "src" / "cli" / "instructflow";
  const fs::path out = TempDir() / "stdout.txt";
  const fs::path err = TempDir() / "stderr.txt";
  const std::string command =
      binary.string() + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(command.c_str());
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = Slurp(out);
  r.err = Slurp(err);
  return r;
}

void ExpectOneLineError(const RunResult& r, const std::string& fragment) {
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, StartsWith("instructflow: error: "));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(fragment));
  EXPECT_EQ(r.out, "");
}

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
