// `instructflow tasks`, `check --task-file`, `check --goal/--predicate` and `run --goal` end to
// end: the example task files validate and their hand-written plans pass or fail with the
// reason; malformed task files are one located line on stderr with exit 2; a free goal on a
// catalog scene runs through the InstructFlow loop with fixture replies (the `command:` server
// tests/data/fixtures/serve_fixture.py; hand-written replies, not model output) and gives the
// same record twice; `solve --task-file` with the example program; an own task file through
// `bench` into `report tables` (replies tests/data/fixtures/bench_sort.fixture.jsonl,
// hand-written).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "cli_runner.h"
#include "core/json.h"

namespace ifl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing_support::RunResult;

fs::path CliGoalsDir() { return testing_support::ScratchDir("cli_goals"); }
RunResult Cli(const std::string& args) { return testing_support::RunCli(args, CliGoalsDir()); }

TEST(CliGoals, ExampleTaskFilesValidate) {
  RunResult r = Cli("tasks validate examples/tasks");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out,
              HasSubstr("sort-into-bowls.toml: ok: task sort-into-bowls (blocks), 3 predicates"));
  EXPECT_THAT(r.out, HasSubstr("square-around-smallest.toml: ok"));
  r = Cli("tasks list");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("two-towers"));
  EXPECT_THAT(r.out, HasSubstr("unstack"));
  r = Cli("tasks show examples/tasks/two-towers.toml --seed 1");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("RavenBelief("));
}

TEST(CliGoals, CheckJudgesTaskFilePlansByTheirPredicates) {
  RunResult r =
      Cli("check --task-file examples/tasks/sort-into-bowls.toml --plan "
          "examples/tasks/sort-into-bowls.plan.json");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("Judged by: predicates"));
  EXPECT_THAT(r.out, HasSubstr("Verdict: feasible, goal met"));
  r =
      Cli("check --task-file examples/tasks/line-without-blue.toml --plan "
          "examples/tasks/line-without-blue.wrong.plan.json");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("Unmoved(object_3) is false: object_3 moved"));
}

TEST(CliGoals, MalformedTaskFileIsOneLocatedLineAndExit2) {
  const fs::path p = CliGoalsDir() / "bad.toml";
  std::ofstream(p) << "name = \"t\"\ndomain = \"blocks\"\ngoal = \"g\"\n[[scene.objects]]\n"
                      "name = \"object_0\"\ncategory = \"block\"\ncolor = \"red\"\n"
                      "position = [0.9, -0.5, 0.02]\n";
  for (const std::string& cmd :
       {"tasks validate " + p.string(),
        "check --task-file " + p.string() + " --plan examples/tasks/sort-into-bowls.plan.json"}) {
    RunResult r = Cli(cmd);
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_THAT(r.err, HasSubstr(p.string() + ":"));
    EXPECT_THAT(r.err, HasSubstr(".objects[0]: object_0 at (0.900, -0.500) is off the table"));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  RunResult r =
      Cli("check --task unstack --seed 1 --predicate \"On(object_4,\" --plan "
          "tests/data/plans/unstack_seed1.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--predicate[0]:1:"));
}

TEST(CliGoals, CheckWithAFreeGoalOnACatalogScene) {
  // The catalog plan puts the green block in the green bowl; the own goal asks for that too,
  // stated by a predicate, and for the teal block to stay where it is (it is moved: false).
  RunResult r =
      Cli("check --task unstack --seed 1 --plan tests/data/plans/unstack_seed1.json "
          "--goal \"Put the green block in the green bowl without moving the orange one\" "
          "--predicate \"Inside(object_1, object_2)\" --predicate \"Unmoved(object_5)\"");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("Unmoved(object_5) is false"));
  r =
      Cli("check --task unstack --seed 1 --plan tests/data/plans/unstack_seed1.json "
          "--goal \"Put the green block in the green bowl\" --predicate \"Inside(object_1, "
          "object_2)\"");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  r =
      Cli("check --task unstack --seed 1 --plan tests/data/plans/unstack_seed1.json "
          "--goal \"Tidy up\" --judge none");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("not judged"));
  EXPECT_THAT(r.out, HasSubstr("Final state: {"));
}

Json ReadRecord(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    // (not the options file of the transcript `run` keeps beside the record)
    if (e.path().extension() == ".json" && !e.path().string().ends_with(".options.json")) {
      return *ReadJsonFile(e.path());
    }
  }
  ADD_FAILURE() << "no record in " << dir;
  return {};
}

TEST(CliGoals, RunWithAFreeGoalEndToEnd) {
  const std::string fixture = "tests/data/fixtures/goal_pink.fixture.jsonl";
  Json records[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path out = CliGoalsDir() / ("runs" + std::to_string(i));
    fs::remove_all(out);
    const fs::path state = CliGoalsDir() / ("state" + std::to_string(i));
    fs::remove_all(state);
    RunResult r =
        Cli("run --task unstack --seed 1 --goal \"Put the pink block in the green bowl\" "
            "--max-rounds 0 --budget 20 --no-cache --out " +
            out.string() + " --llm \"command:python3 tests/data/fixtures/serve_fixture.py " +
            fixture + " " + state.string() + "\"");
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_THAT(r.out, HasSubstr("(judged by judge)"));
    records[i] = ReadRecord(out);
  }
  const Json& rec = records[0];
  EXPECT_EQ(rec["goal"], "Put the pink block in the green bowl");
  EXPECT_THAT(rec["task"].get<std::string>(), ::testing::StartsWith("unstack~goal-"));
  const Json& goal = rec["rounds"].back()["check"]["goal"];
  EXPECT_EQ(goal["judged_by"], "judge");
  EXPECT_EQ(goal["met"], true);
  EXPECT_EQ(goal["details"]["judge"]["verdict"]["objects"], Json::array({"object_4", "object_2"}));
  // The same inputs give the same record (timings aside).
  for (const char* key : {"task", "goal", "success"}) EXPECT_EQ(records[0][key], records[1][key]);
  // The judge's verdict and replies (the malformed first reply was re-asked once).
  for (int i = 0; i < 2; ++i) {
    const Json& g = records[i]["rounds"].back()["check"]["goal"];
    EXPECT_EQ(g["reason"], "object_4 (pink) rests in object_2 (the green bowl)");
    ASSERT_EQ(g["details"]["judge"]["exchanges"].size(), 2u);
    EXPECT_EQ(g["details"]["judge"]["exchanges"][0]["reply"],
              "Yes, the pink block is in the bowl.");
    EXPECT_EQ(g["details"]["judge"]["verdict"], goal["details"]["judge"]["verdict"]);
  }
  EXPECT_EQ(records[0]["rounds"].back()["check"]["execution"]["plan"],
            records[1]["rounds"].back()["check"]["execution"]["plan"]);
}

// With --llm-record the judge's answers (the planning model judges by default) go into the
// transcript too, so `demo` replays the judged episode offline with the same verdict.
TEST(CliGoals, ARecordedOwnGoalEpisodeReplaysWithItsJudge) {
  const fs::path transcript = CliGoalsDir() / "own.jsonl";
  fs::remove(transcript);
  fs::remove(CliGoalsDir() / "own.jsonl.options.json");
  const fs::path state = CliGoalsDir() / "state-record";
  fs::remove_all(state);
  RunResult r = Cli(
      "run --task unstack --seed 1 --goal \"Put the pink block in the green bowl\" --max-rounds 0 "
      "--budget 20 --no-cache --no-record --llm-record " +
      transcript.string() +
      " --llm \"command:python3 tests/data/fixtures/serve_fixture.py "
      "tests/data/fixtures/goal_pink.fixture.jsonl " +
      state.string() + "\"");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  std::ifstream in(transcript);
  int judged = 0;
  for (std::string line; std::getline(in, line);) {
    judged += line.find("\"role\":\"judge\"") != std::string::npos ||
              line.find("\"role\": \"judge\"") != std::string::npos;
  }
  EXPECT_EQ(judged, 2);  // the malformed first verdict and the re-asked one
  RunResult demo =
      Cli("demo --task unstack --seed 1 --no-record --transcript " + transcript.string());
  ASSERT_EQ(demo.code, 0) << demo.out << demo.err;
  EXPECT_THAT(demo.out, HasSubstr("Goal: Put the pink block in the green bowl"));
  EXPECT_THAT(demo.out, HasSubstr("(judged by judge)"));
  EXPECT_THAT(demo.out, HasSubstr("== Result: SUCCESS"));
}

// The transcript `run` keeps by default (no --llm-record) holds the judge's answers too:
// `demo` replays the judged episode, and `run --resume` of it asks the live model nothing
// (its fixture has no reply at all), the judge's verdict included.
TEST(CliGoals, TheKeptTranscriptHoldsTheJudgeAnswers) {
  const fs::path out = CliGoalsDir() / "kept-judge";
  fs::remove_all(out);
  const fs::path state = CliGoalsDir() / "state-kept-judge";
  fs::remove_all(state);
  const std::string goal = "--goal \"Put the pink block in the green bowl\"";
  RunResult r = Cli("run --task unstack --seed 1 " + goal +
                    " --max-rounds 0 --budget 20 --no-cache --out " + out.string() +
                    " --llm \"command:python3 tests/data/fixtures/serve_fixture.py "
                    "tests/data/fixtures/goal_pink.fixture.jsonl " +
                    state.string() + "\"");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  fs::path transcript;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.path().string().ends_with(".transcript.jsonl")) transcript = e.path();
  }
  ASSERT_FALSE(transcript.empty()) << "no transcript kept in " << out;
  int lines = 0, judged = 0;
  {
    std::ifstream in(transcript);
    for (std::string line; std::getline(in, line);) {
      lines += line.empty() ? 0 : 1;
      judged += line.find("\"role\":\"judge\"") != std::string::npos;
    }
  }
  EXPECT_EQ(judged, 2);  // the malformed first verdict and the re-asked one
  EXPECT_EQ(lines, 4);   // planner, codegen and the two judge answers
  RunResult demo =
      Cli("demo --task unstack --seed 1 --no-record --transcript " + transcript.string());
  ASSERT_EQ(demo.code, 0) << demo.out << demo.err;
  EXPECT_THAT(demo.out, HasSubstr("(judged by judge)"));
  EXPECT_THAT(demo.out, HasSubstr("== Result: SUCCESS"));
  const fs::path empty = CliGoalsDir() / "no-replies.fixture.jsonl";
  std::ofstream(empty) << "";
  fs::remove_all(CliGoalsDir() / "state-no-replies");
  RunResult resumed =
      Cli("run --resume " + transcript.string() +
          " --no-cache --no-record --llm \"command:python3 "
          "tests/data/fixtures/serve_fixture.py " +
          empty.string() + " " + (CliGoalsDir() / "state-no-replies").string() + "\"");
  ASSERT_EQ(resumed.code, 0) << resumed.out << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr("(judged by judge)"));
  EXPECT_THAT(resumed.out, HasSubstr("Resumed: 4 answers from the transcript, no live call"));
}

TEST(CliGoals, SolveSamplesAnOwnProgramOnATaskFile) {
  RunResult r =
      Cli("solve --task-file examples/tasks/sort-into-bowls.toml --seed 2 --quiet --program "
          "examples/tasks/sort-into-bowls.program.py");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("Task sort-into-bowls seed 2: 2 parameters, budget 500"));
  EXPECT_THAT(r.out, HasSubstr("Goal (sort-into-bowls): met: all 3 goal predicates hold"));
  // A program that leaves the yellow block out: CCSP finds its plan, the predicate says why the
  // goal is not met.
  const fs::path partial = CliGoalsDir() / "partial.py";
  {
    std::ifstream in("examples/tasks/sort-into-bowls.program.py");
    std::ofstream out(partial);
    for (std::string line; std::getline(in, line);) {
      if (line.find("if block.category != \"block\"") != std::string::npos) {
        out << "        if block.color == \"yellow\":\n            continue\n";
      }
      out << line << "\n";
    }
  }
  r = Cli("solve --task-file examples/tasks/sort-into-bowls.toml --quiet --program " +
          partial.string());
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("CCSP: feasible plan"));
  EXPECT_THAT(r.out, HasSubstr("Goal (sort-into-bowls): not met"));
  EXPECT_THAT(r.out, HasSubstr("Inside(object_5, object_2) is false"));
  // --task-file and --task together: one line, exit 2.
  r = Cli("solve --task-file examples/tasks/sort-into-bowls.toml --task unstack --program " +
          partial.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--task-file gives the task"));
}

TEST(CliGoals, AnOwnTaskFileThroughBenchIntoTheTables) {
  const fs::path store = CliGoalsDir() / "own.sqlite";
  fs::remove(store);
  const std::string llm =
      "command:python3 tests/data/fixtures/serve_bench_fixture.py "
      "tests/data/fixtures/bench_sort.fixture.jsonl";
  RunResult r =
      Cli("bench --tasks examples/tasks/sort-into-bowls.toml --methods instructflow "
          "--seeds 1-2 --budget 50 --max-rounds 1 --no-cache --no-progress --store " +
          store.string() + " --llm \"" + llm + "\"");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, ::testing::StartsWith("bench: 2 stored (2 successful)"));
  r = Cli("report tables --store " + store.string() + " --tables 1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("| Method | Sort-into-bowls | Avg |"));
  EXPECT_THAT(r.out, HasSubstr("| InstructFlow | 100% (2/2) | 100% |"));
}

// bench --vision --goal-check both: the methods' keys get "~vision", the VLM's verdict is kept
// beside the programmatic one, and `report tables` prints Table 5 and the agreement table.
// Replies: tests/data/fixtures/vision_unstack.fixture.jsonl (hand-written, not model output:
// a program that moves the pink block into the green bowl, which misses the unstack goal, and
// a VLM verdict that calls it met).
TEST(CliGoals, BenchWithVisionAndBothGoalChecksIntoTables5AndVlm) {
  const fs::path store = CliGoalsDir() / "vision.sqlite";
  fs::remove(store);
  const fs::path log = CliGoalsDir() / "vision.log";
  fs::remove(log);
  const std::string llm =
      "command:python3 tests/data/fixtures/serve_bench_fixture.py "
      "tests/data/fixtures/vision_unstack.fixture.jsonl " +
      log.string();
  const std::string grid =
      "bench --tasks unstack --methods instructflow,proc3s --budget 20 --max-rounds 0 "
      "--no-cache --no-progress --store " +
      store.string() + " --llm \"" + llm + "\"";
  RunResult r = Cli(grid + " --seeds 1 --vision --goal-check both");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, ::testing::StartsWith("bench: 2 stored (0 successful)"));
  std::ifstream in(log);
  int judged = 0;
  for (std::string line; std::getline(in, line);) judged += line.ends_with("\tjudge");
  EXPECT_EQ(judged, 2);  // one VLM verdict per executed plan
  // The programmatic store configuration differs: refused with one line.
  r = Cli(grid + " --seeds 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("goal_check"));
  r = Cli("report tables --store " + store.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Table 5"));
  EXPECT_THAT(r.out, HasSubstr("| InstructFlow (w/ vision) | 0% (0/1) | 0% |"));
  EXPECT_THAT(r.out, HasSubstr("| PRoC3S (w/ vision) | 0% (0/1) | 0% |"));
  const std::size_t vlm = r.out.find("VLM goal check: agreement");
  ASSERT_NE(vlm, std::string::npos) << r.out;
  EXPECT_THAT(r.out.substr(vlm), HasSubstr("| PRoC3S (w/ vision) | 0% (0/1) | 0% |")) << r.out;
  r = Cli("bench --tasks star --methods instructflow --seeds 1 --vision --store " + store.string() +
          " --llm \"" + llm + "\"");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("--vision: task star has no tabletop scene"));
}

// check --goal-check both on a task file: its predicates decide, the VLM's verdict (a
// hand-written fixture reply) is printed beside it; a drawing task has no renders for a VLM.
TEST(CliGoals, CheckPrintsBothVerdictsAndRefusesAVlmWithoutPictures) {
  RunResult r =
      Cli("check --task-file examples/tasks/sort-into-bowls.toml --plan "
          "examples/tasks/sort-into-bowls.plan.json --goal-check both --judge \"command:python3 "
          "tests/data/fixtures/serve_bench_fixture.py "
          "tests/data/fixtures/vision_unstack.fixture.jsonl\"");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("Judged by: predicates"));
  EXPECT_THAT(r.out, HasSubstr("VLM verdict: met: fixture verdict"));
  EXPECT_THAT(r.out, HasSubstr("The VLM agrees with the programmatic check"));
  r =
      Cli("check --task star --seed 1 --plan tests/data/plans/star_seed1.json --goal-check vlm "
          "--judge none");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("task star has none"));
  r =
      Cli("check --task unstack --seed 1 --plan tests/data/plans/unstack_seed1.json "
          "--goal-check vlm");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("needs a judge model"));
}

}  // namespace
}  // namespace ifl
