// `run` keeps its transcript beside the record and `run --resume` continues an interrupted
// episode: the answers already paid for are replayed, and only the missing ones are asked
// (the `command:` fixture server tests/data/fixtures/serve_fixture.py; hand-written replies,
// not model output).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "core/json.h"

namespace ifl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing_support::RunResult;

fs::path CliResumeDir() { return testing_support::ScratchDir("cli_resume"); }
RunResult CliResumeCli(const std::string& args) {
  return testing_support::RunCli(args, CliResumeDir());
}

// The lines [begin, end) of the collision-repair fixture (planner, codegen, constraints,
// planner, codegen) as a fixture file of their own.
fs::path FixturePart(const std::string& name, std::size_t begin, std::size_t end) {
  std::ifstream in("tests/data/fixtures/collision_repair.fixture.jsonl");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) {
    if (!l.empty()) lines.push_back(l);
  }
  EXPECT_EQ(lines.size(), 5u);
  const fs::path p = CliResumeDir() / name;
  std::ofstream out(p);
  for (std::size_t i = begin; i < end && i < lines.size(); ++i) out << lines[i] << "\n";
  return p;
}

std::string Model(const fs::path& fixture, const fs::path& state) {
  return "\"command:python3 tests/data/fixtures/serve_fixture.py " + fixture.string() + " " +
         state.string() + "\"";
}

TEST(CliResume, AnInterruptedEpisodeResumesWithoutPayingAgain) {
  const fs::path out = CliResumeDir() / "runs";
  fs::remove_all(out);
  fs::remove_all(CliResumeDir() / "state1");
  fs::remove_all(CliResumeDir() / "state2");
  const std::string episode =
      "run --task unstack --seed 7 --scene tests/data/fixtures/covered_unstack.scene.json "
      "--budget 40 --no-cache --out " +
      out.string();
  // The model answers the first three requests, then fails: the episode ends as llm_error.
  RunResult first = CliResumeCli(
      episode + " --llm " + Model(FixturePart("first.jsonl", 0, 3), CliResumeDir() / "state1"));
  ASSERT_EQ(first.code, 1) << first.out << first.err;
  EXPECT_THAT(first.out, HasSubstr("llm_error"));
  const fs::path transcript = out / "instructflow-unstack-seed7.transcript.jsonl";
  ASSERT_TRUE(fs::exists(transcript));
  ASSERT_TRUE(fs::exists(transcript.string() + ".options.json"));
  {
    std::ifstream in(transcript);
    int lines = 0;
    for (std::string l; std::getline(in, l);) lines += l.empty() ? 0 : 1;
    EXPECT_EQ(lines, 3);  // every answer paid for is kept
  }
  // Starting it again from scratch is refused: it would pay for the same answers again.
  RunResult again = CliResumeCli(
      episode + " --llm " + Model(FixturePart("first.jsonl", 0, 3), CliResumeDir() / "state1"));
  testing_support::ExpectOneLineError(again, "is the transcript of an interrupted episode");
  // Resumed with a model that has only the two missing answers: the episode completes.
  RunResult resumed =
      CliResumeCli("run --resume " + transcript.string() + " --no-cache --llm " +
                   Model(FixturePart("rest.jsonl", 3, 5), CliResumeDir() / "state2"));
  ASSERT_EQ(resumed.code, 0) << resumed.out << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr("Resuming " + transcript.string() + " (3 answers kept)"));
  EXPECT_THAT(resumed.out, HasSubstr("== Result: SUCCESS (success) after 1 feedback round"));
  EXPECT_THAT(resumed.out,
              HasSubstr("Resumed: 3 answers from the transcript, then the live model"));
  EXPECT_TRUE(fs::exists(out / "instructflow-unstack-seed7.json"));
  // the live model was asked exactly the two missing questions
  EXPECT_EQ(testing_support::Slurp(CliResumeDir() / "state2" / "planner.count"), "1");
  EXPECT_EQ(testing_support::Slurp(CliResumeDir() / "state2" / "codegen.count"), "1");
  EXPECT_FALSE(fs::exists(CliResumeDir() / "state2" / "constraints.count"));
  // Options of the interrupted run are not given again.
  testing_support::ExpectOneLineError(
      CliResumeCli("run --resume " + transcript.string() + " --budget 5"),
      "run --resume takes --budget from the interrupted run's");
}

// `bench` keeps each episode's answers beside the store while it runs: an episode whose model
// failed mid-way is resumed by the next bench run, which asks only the missing questions.
TEST(CliResume, AnInterruptedBenchEpisodeResumesWithoutPayingAgain) {
  const fs::path store = CliResumeDir() / "bench.sqlite";
  for (const fs::path& p : {store, fs::path(store.string() + ".transcripts"), CliResumeDir() / "b1",
                            CliResumeDir() / "b2"}) {
    fs::remove_all(p);
  }
  const std::string grid =
      "bench --tasks tests/data/fixtures/covered_unstack.task.toml --methods instructflow "
      "--seeds 7 --budget 40 --no-cache --no-progress --store " +
      store.string();
  RunResult first = CliResumeCli(grid + " --llm " +
                                 Model(FixturePart("b_first.jsonl", 0, 3), CliResumeDir() / "b1"));
  ASSERT_EQ(first.code, 1) << first.out << first.err;
  EXPECT_THAT(first.out, HasSubstr("0 stored"));
  std::vector<fs::path> kept;
  for (const auto& e : fs::directory_iterator(store.string() + ".transcripts")) {
    kept.push_back(e.path());
  }
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_THAT(kept[0].filename().string(), ::testing::StartsWith("covered-unstack_instructflow_7-"));
  {
    std::ifstream in(kept[0]);
    int lines = 0;
    for (std::string l; std::getline(in, l);) lines += l.empty() ? 0 : 1;
    EXPECT_EQ(lines, 3);  // the three answers paid for
  }
  RunResult second = CliResumeCli(grid + " --llm " +
                                  Model(FixturePart("b_rest.jsonl", 3, 5), CliResumeDir() / "b2"));
  ASSERT_EQ(second.code, 0) << second.out << second.err;
  EXPECT_THAT(second.out, HasSubstr("1 stored (1 successful)"));
  // the live model was asked exactly the two missing questions, and the transcript is gone
  EXPECT_EQ(testing_support::Slurp(CliResumeDir() / "b2" / "planner.count"), "1");
  EXPECT_EQ(testing_support::Slurp(CliResumeDir() / "b2" / "codegen.count"), "1");
  EXPECT_FALSE(fs::exists(CliResumeDir() / "b2" / "constraints.count"));
  EXPECT_FALSE(fs::exists(kept[0]));
}

}  // namespace
}  // namespace ifl
