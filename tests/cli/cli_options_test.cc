// End-to-end tests of options that must do what they say: `demo` refuses a method option
// that a replay cannot honour and prints the options it uses, and every command checks drawing
// plans in the same twin by default (the embodied one, named in --help; --planar opts out).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "core/json.h"
#include "eval/results_store.h"

namespace ifl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

using testing_support::ExpectOneLineError;
using testing_support::RunResult;

fs::path CliOptionsDir() { return testing_support::ScratchDir("cli_options"); }

RunResult CliOptionsRunCli(const std::string& args) {
  return testing_support::RunCli(args, CliOptionsDir());
}

const std::string kDemo = "demo --task unstack --seed 0 --no-record ";

TEST(CliDemoTest, RefusesOptionsTheTranscriptWasNotRecordedWith) {
  // data/transcripts/unstack-seed0.jsonl.options.json: instructflow, 5 rounds, computed
  // reasoning, the paper's budget, the embodied twin.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--method proc3s", "--method proc3s cannot be honoured: the transcript "},
      {"--budget 3", "--budget 3 cannot be honoured"},
      {"--max-rounds 2", "--max-rounds 2 cannot be honoured"},
      {"--reasoning llm", "--reasoning llm cannot be honoured"},
      {"--planar", "--planar cannot be honoured"},
  };
  for (const auto& [option, fragment] : cases) {
    SCOPED_TRACE(option);
    const RunResult r = CliOptionsRunCli(kDemo + option);
    ExpectOneLineError(r, "demo: " + fragment);
    EXPECT_THAT(r.err, HasSubstr("unstack-seed0.jsonl was recorded with "));
  }
  const RunResult method = CliOptionsRunCli(kDemo + "--method proc3s");
  EXPECT_THAT(method.err, HasSubstr("was recorded with --method instructflow"));
  EXPECT_THAT(CliOptionsRunCli(kDemo + "--budget 3").err,
              HasSubstr("was recorded with --budget 0"));
  EXPECT_THAT(CliOptionsRunCli(kDemo + "--planar").err, HasSubstr("was recorded with no --planar"));
}

TEST(CliDemoTest, PrintsTheRecordedOptionsAndAcceptsTheSameOnes) {
  // Options equal to the recorded ones (and --threads, which changes no result) are honoured.
  const RunResult r =
      CliOptionsRunCli(kDemo + "--method instructflow --budget 0 --max-rounds 5 --threads 2");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, StartsWith("Replaying the recorded model transcript "));
  EXPECT_THAT(r.out, HasSubstr("unstack-seed0.jsonl with its recorded options: --method "
                               "instructflow --max-rounds 5 --reasoning computed --budget 0\n"));
  EXPECT_THAT(r.out, HasSubstr("\n== instructflow on unstack (seed 0)"));
  EXPECT_THAT(r.out, HasSubstr("== Result: SUCCESS"));
  EXPECT_THAT(r.out, Not(HasSubstr("Drawing twin")));  // a blocks task has one twin
}

// `demo` without options replays the shipped InstructFlow repair on the traps suite
// (data/transcripts/tight-row-seed1, recorded from a model): round 0 fails in the twin (the
// fingers of a centred grasp hit the neighbours), the constraint generator states a
// constraint, the planner adds reasoning nodes and a relocation step, the changed subgoal blocks
// are regenerated, round 1 fails again and round 2 succeeds.
TEST(CliDemoTest, TheDefaultDemoShowsARepair) {
  const RunResult r = CliOptionsRunCli("demo --no-record");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("tight-row-seed1.jsonl with its recorded options"));
  EXPECT_THAT(r.out, HasSubstr("Goal: Put the green block in the green bowl"));
  EXPECT_THAT(r.out, HasSubstr("-- Round 0 (construct)"));
  EXPECT_THAT(r.out, HasSubstr("Collision detected between object_1 object gripper finger"));
  EXPECT_THAT(r.out, HasSubstr("\nDiagnosis: "));
  EXPECT_THAT(r.out, HasSubstr("\nConstraint: "));
  EXPECT_THAT(r.out, HasSubstr("-- Round 1 (feedback)"));
  EXPECT_THAT(r.out, HasSubstr("+ n5 object_selection_reasoning_node"));
  EXPECT_THAT(r.out, HasSubstr("+ n6 plan_logic_reasoning_node"));
  EXPECT_THAT(r.out, HasSubstr("plan order: [n1, n2] -> [n8, n1, n2]"));
  EXPECT_THAT(r.out, HasSubstr("blocks changed [0,1,2,3]"));
  EXPECT_THAT(r.out, HasSubstr("-- Round 2 (feedback)"));
  EXPECT_THAT(r.out, HasSubstr("== Result: SUCCESS (success) after 2 feedback rounds: goal met"));
  const RunResult list = CliOptionsRunCli("demo --list");
  ASSERT_EQ(list.code, 0) << list.err;
  EXPECT_THAT(list.out,
              HasSubstr("tight-row-seed1                    instructflow  SUCCESS after 2 "
                        "feedback rounds\n"));
  EXPECT_THAT(list.out,
              HasSubstr("keep-blue-seed1                    instructflow  SUCCESS after 1 "
                        "feedback round\n"));
  EXPECT_THAT(list.out,
              HasSubstr("methods/proc3s--bowl-pair-seed1    proc3s        SUCCESS after 2 "
                        "feedback rounds\n"));
  EXPECT_THAT(list.out, HasSubstr("methods/proc3s--unstack-seed0      proc3s"));
}

// `demo --list` names every shipped transcript (InstructFlow's and the other methods') with
// its method and recorded outcome (the names hold no regex metacharacters).
TEST(CliDemoTest, ListNamesEveryShippedTranscript) {
  const RunResult list = CliOptionsRunCli("demo --list");
  ASSERT_EQ(list.code, 0) << list.err;
  const fs::path root = fs::path(IFL_SOURCE_DIR) / "data" / "transcripts";
  int shipped = 0;
  for (const fs::path& dir : {root, root / "methods"}) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() != ".jsonl") continue;
      const std::string name = (dir == root ? "" : "methods/") + e.path().stem().string();
      SCOPED_TRACE(name);
      EXPECT_THAT(list.out,
                  testing::ContainsRegex("\n  " + name +
                                         " +[a-z0-9-]+ +[A-Z_]+ after [0-9]+ feedback round"));
      ++shipped;
    }
  }
  EXPECT_GE(shipped, 22);
}

// The earlier default, the own-goal repair on the pyramid scene (recorded from a model, the goal
// judged by the same model), stays shipped and reachable by its task and seed.
TEST(CliDemoTest, TheOwnGoalRepairStaysReachable) {
  const RunResult r = CliOptionsRunCli("demo --task pyramid --seed 3 --no-record");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("pyramid-seed3.jsonl with its recorded options"));
  EXPECT_THAT(r.out, HasSubstr("Goal: Put every block into the bowl of its colour"));
  EXPECT_THAT(r.out, HasSubstr("\nConstraint: "));
  EXPECT_THAT(r.out, HasSubstr("_reasoning_node"));
  EXPECT_THAT(r.out, HasSubstr("(judged by judge)"));
  EXPECT_THAT(r.out, HasSubstr("== Result: SUCCESS (success) after 4 feedback rounds: goal met"));
  const RunResult list = CliOptionsRunCli("demo --list");
  ASSERT_EQ(list.code, 0) << list.err;
  EXPECT_THAT(list.out, HasSubstr("SUCCESS after 4 feedback rounds, own goal"));
}

// CLI11 wraps nothing, but collapse whitespace so the check does not depend on the layout.
std::string Collapsed(std::string text) {
  return std::regex_replace(text, std::regex("\\s+"), " ");
}

TEST(CliDrawingTwinTest, EveryCommandNamesTheSameDefaultInItsHelp) {
  for (const std::string command : {"run", "demo", "bench", "solve", "check"}) {
    SCOPED_TRACE(command);
    const RunResult r = CliOptionsRunCli(command + " --help");
    EXPECT_EQ(r.code, 0) << r.err;
    const std::string help = Collapsed(r.out);
    EXPECT_THAT(help, HasSubstr("--planar drawing: check plans in the planar twin instead of the "
                                "default, the embodied (UR5e holding the pen) twin of the "
                                "paper's runs"));
    EXPECT_THAT(help, Not(HasSubstr("--embodied")));
  }
}

TEST(CliDrawingTwinTest, CheckUsesTheEmbodiedTwinUnlessPlanar) {
  const std::string check = "check --task star --seed 1 --plan tests/data/plans/star_seed1.json";
  const RunResult embodied = CliOptionsRunCli(check);
  EXPECT_EQ(embodied.code, 0) << embodied.out << embodied.err;
  EXPECT_THAT(embodied.out, StartsWith("Drawing twin: embodied (UR5e holding the pen)\n"));
  const RunResult planar = CliOptionsRunCli(check + " --planar");
  EXPECT_EQ(planar.code, 0) << planar.out << planar.err;
  EXPECT_THAT(planar.out, StartsWith("Drawing twin: planar (--planar)\n"));
  const RunResult blocks =
      CliOptionsRunCli("check --task pyramid --seed 1 --plan tests/data/plans/pyramid_seed1.json");
  EXPECT_THAT(blocks.out, Not(HasSubstr("Drawing twin")));
}

// `bench` replays the shipped star transcript (recorded in the embodied twin with the default
// options): the stored record says the episode ran embodied, and --planar says planar.
TEST(CliDrawingTwinTest, BenchRecordsTheEmbodiedTwinUnlessPlanar) {
  fs::remove_all(CliOptionsDir() / "stores");
  fs::create_directories(CliOptionsDir() / "stores");
  auto embodied_of = [](const std::string& extra, const std::string& name) {
    const std::string store = (CliOptionsDir() / "stores" / name).string();
    const RunResult r = CliOptionsRunCli(
        "bench --tasks star --methods instructflow --seeds 1 --no-cache --no-progress "
        "--llm replay:data/transcripts/star-seed1.jsonl --store " +
        store + " " + extra);
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    auto s = eval::ResultsStore::Open(store, /*read_only=*/true);
    EXPECT_TRUE(s) << s.error().ToString();
    auto all = s ? s->All() : Result<std::vector<eval::StoredEpisode>>{};
    EXPECT_TRUE(all && all->size() == 1u);
    if (!all || all->size() != 1u) return Json();
    auto record = ParseJson((*all)[0].record, name);
    EXPECT_TRUE(record);
    EXPECT_EQ((*record)["result"]["status"], "success");
    return record ? (*record)["bench"]["embodied"] : Json();
  };
  EXPECT_EQ(embodied_of("", "embodied.sqlite"), true);
  EXPECT_EQ(embodied_of("--planar", "planar.sqlite"), false);
}

TEST(CliNumericOptionsTest, OutOfRangeValuesAreOneLineErrorsNotSilentDefaults) {
  // Each would once have wrapped, saturated, clamped or meant the default.
  const std::string solve = "solve --task unstack --program /nonexistent.py ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {solve + "--seed -1",
       "--seed: expected a whole number from 0 to 18446744073709551615, got '-1'"},
      {solve + "--seed 99999999999999999999999", "got '99999999999999999999999'"},
      {solve + "--seed 1e3", "got '1e3'"},
      {solve + "--budget -5", "--budget: expected a sample budget"},
      {solve + "--budget 1000000000000", "from 0 to 1000000"},
      {solve + "--noise nan", "--noise: expected a finite number >= 0, got 'nan'"},
      {solve + "--noise -0.1", "got '-0.1'"},
      {solve + "--threads 100000", "--threads: expected a thread count from 1 to 256"},
      {solve + "--threads 0", "got '0'"},
      {solve + "--batch 0", "--batch: expected a batch size from 1"},
      {"run --task unstack --seed -3 --llm replay:/nonexistent", "--seed: expected a whole number"},
      {"run --task unstack --threads 100000 --llm replay:/nonexistent", "--threads"},
      {"check --task unstack --noise inf --plan /nonexistent", "--noise: expected a finite number"},
      {"bench --tasks unstack --budget -5 --llm replay:/nonexistent", "--budget"},
      {"solve --task unstack --program p.py --seed abc", "--seed: expected a whole number"},
  };
  for (const auto& [args, fragment] : cases) {
    SCOPED_TRACE(args);
    ExpectOneLineError(CliOptionsRunCli(args), fragment);
  }
  // --help still exits 0 with its text
  const RunResult help = CliOptionsRunCli("solve --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_THAT(help.out, HasSubstr("--seed"));
}

}  // namespace
}  // namespace ifl
