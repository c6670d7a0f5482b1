// End to end tests of `instructflow bench` (the grid run): a tiny grid (the line task,
// InstructFlow, a few seeds, clean and noisy conditions) against a fixture model — the
// stateless `command:` server tests/data/fixtures/serve_bench_fixture.py answering from
// tests/data/fixtures/bench_line.fixture.jsonl (hand-written replies, not model output).
// Checked: every episode is stored with its noise condition, a rerun runs nothing, a SIGKILL
// mid-run followed by a rerun completes exactly the missing episodes, episodes that cannot
// run are listed and not stored, and `report tables` reads the result.
#include <fmt/core.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "core/json.h"
#include "eval/grid.h"
#include "eval/results_store.h"
#include "store_kill_harness.h"

namespace ifl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing_support::RunResult;

const std::string kServer = "tests/data/fixtures/serve_bench_fixture.py";
const std::string kFixture = "tests/data/fixtures/bench_line.fixture.jsonl";

fs::path CliBenchRunDir() { return testing_support::ScratchDir("cli_bench_run"); }

RunResult CliBenchRunRunCli(const std::string& args) {
  return testing_support::RunCli(args, CliBenchRunDir());
}

std::string Binary() {
  const char* build = std::getenv("IFL_BUILD_DIR");
  return (fs::path(build ? build : "build") / "src" / "cli" / "instructflow").string();
}

// The fixture model, logging one line per request to `log`.
std::string LlmSpec(const fs::path& log) {
  return "command:python3 " + kServer + " " + kFixture + " " + log.string();
}

int Lines(const fs::path& file, const std::string& fragment) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.find(fragment) != std::string::npos;
  return n;
}

// Small CCSP budgets and no response cache: fast, and every answer comes from the fixture.
const std::string kCommon =
    "--tasks line --methods instructflow --budget 20 --no-cache "
    "--no-progress";

class CliBenchRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(CliBenchRunDir());
    fs::create_directories(CliBenchRunDir());
  }
  void TearDown() override { fs::remove_all(CliBenchRunDir()); }
  fs::path Path(const std::string& name) { return CliBenchRunDir() / name; }
};

TEST_F(CliBenchRunTest, StoresEveryEpisodeAndARerunRunsNothing) {
  const fs::path store = Path("r.sqlite"), log = Path("calls.log");
  // CCSP budget 2: some rounds fail, so feedback (and its noise) reaches the agents.
  const std::string args =
      "bench --tasks line --methods instructflow --no-cache --no-progress"
      " --budget 2 --seeds 1-3 --max-rounds 1 --pose-noise 0,0.01"
      " --feedback-noise "
      "none,incorrect --jobs 2 --llm-concurrency 1 --store " +
      store.string() + " --llm \"" + LlmSpec(log) + "\"";
  RunResult first = CliBenchRunRunCli(args);
  ASSERT_EQ(first.code, 0) << first.out << first.err;
  EXPECT_THAT(first.out, StartsWith("bench: 12 stored ("));
  EXPECT_THAT(first.out, HasSubstr(", 0 already in " + store.string() + ", 0 could not run\n"));
  EXPECT_THAT(first.err, HasSubstr("bench: 12 episodes in the grid (tasks 1 × methods 1 × noise "
                                   "conditions 4 × seeds 3)"));

  eval::Grid grid{{"line"}, {"instructflow"}, {1, 2, 3}};
  grid.conditions = eval::NoiseConditions(
      {0, 0.01}, {eval::FeedbackNoise::kNone, eval::FeedbackNoise::kIncorrect});
  int clean_successes = 0;
  {
    auto opened = eval::ResultsStore::Open(store, /*read_only=*/true);
    ASSERT_TRUE(opened) << opened.error().ToString();
    auto done = opened->DoneKeys();
    ASSERT_TRUE(done);
    const auto keys = grid.Keys();
    EXPECT_EQ(*done, std::set<eval::EpisodeKey>(keys.begin(), keys.end()));
    for (const auto& key : keys) {
      auto text = opened->RecordText(key);
      ASSERT_TRUE(text) << key.ToString();
      auto record = ParseJson(*text, key.ToString());
      ASSERT_TRUE(record);
      // The record names its condition (noisy keys only) and the run's configuration.
      EXPECT_EQ(record->contains("noise"), !key.noise.IsClean()) << key.ToString();
      if (!key.noise.IsClean()) {
        EXPECT_EQ((*record)["noise"], key.noise.ToJson());
      }
      EXPECT_EQ((*record)["bench"]["llm"], LlmSpec(log));
      EXPECT_EQ((*record)["bench"]["budget"], 2);
    }
    auto summaries = opened->Summaries();
    ASSERT_TRUE(summaries);
    for (const auto& s : *summaries) clean_successes += s.key.noise.IsClean() && s.success;

    // The noise reached the agents: under pose noise the state they were shown differs
    // from the truth (which the simulators and execution keep), and under incorrect feedback
    // the violation lines the constraint agent read name other objects.
    auto record = [&](int seed, eval::NoiseCondition c) {
      return *ParseJson(*opened->RecordText({"line", "instructflow", seed, c}), "record");
    };
    const eval::NoiseCondition clean, pose{0.01, eval::FeedbackNoise::kNone},
        wrong{0.0, eval::FeedbackNoise::kIncorrect}, both{0.01, eval::FeedbackNoise::kIncorrect};
    int with_feedback = 0;
    for (int seed = 1; seed <= 3; ++seed) {
      EXPECT_EQ(record(seed, pose)["scene"], record(seed, clean)["scene"]);
      EXPECT_NE(record(seed, pose)["initial_state"], record(seed, clean)["initial_state"]);
      // One pose-noise stream per seed, whatever else the condition holds.
      EXPECT_EQ(record(seed, both)["initial_state"], record(seed, pose)["initial_state"]);
      EXPECT_EQ(record(seed, wrong)["initial_state"], record(seed, clean)["initial_state"]);
      auto violations = [](const Json& r) {
        std::vector<std::string> lines;
        for (const auto& exchange : r["exchanges"]) {
          if (exchange["role"] != "constraints" || exchange["round"] != 0) continue;
          for (const auto& m : exchange["messages"]) {
            std::istringstream text(m["content"].get<std::string>());
            for (std::string line; std::getline(text, line);) {
              if (line.find(" occurrences: Step ") != std::string::npos) lines.push_back(line);
            }
          }
        }
        return lines;
      };
      const auto truth = violations(record(seed, clean));
      if (truth.empty()) continue;  // round 0 passed: no feedback to perturb
      ++with_feedback;
      const auto noisy = violations(record(seed, wrong));
      ASSERT_EQ(noisy.size(), truth.size()) << "seed " << seed;
      EXPECT_NE(noisy, truth) << "seed " << seed;
    }
    // At CCSP budget 2 some clean episode needs a feedback round (deterministic per seed).
    EXPECT_GT(with_feedback, 0);
  }
  // Every episode asked the planner at least once.
  const int planner_calls = Lines(log, "\tplanner");
  EXPECT_GE(planner_calls, 12);

  RunResult again = CliBenchRunRunCli(args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(again.out, "bench: 0 stored (0 successful), 12 already in " + store.string() +
                           ", 0 could not run\n");
  EXPECT_EQ(Lines(log, "\tplanner"), planner_calls);  // no model call at all

  RunResult t1 = CliBenchRunRunCli("report tables --store " + store.string() + " --tables 1");
  ASSERT_EQ(t1.code, 0) << t1.err;
  EXPECT_EQ(t1.out, fmt::format("**Table 1: Task success rate (%) by task and method**\n\n"
                                "| Method | Line | Avg |\n|---|---|---|\n"
                                "| InstructFlow | {0:.0f}% ({1}/3) | {0:.0f}% |\n",
                                100.0 * clean_successes / 3, clean_successes));
  RunResult t3 = CliBenchRunRunCli("report tables --store " + store.string() + " --tables 3,4");
  ASSERT_EQ(t3.code, 0) << t3.err;
  EXPECT_THAT(t3.out, HasSubstr("| InstructFlow | σ = 0.01 | "));
  EXPECT_THAT(t3.out, HasSubstr("| InstructFlow | Incorrect feedback | "));
}

TEST_F(CliBenchRunTest, SigkillMidRunThenRerunCompletesExactlyTheMissingEpisodes) {
  const fs::path store = Path("k.sqlite"), log = Path("calls.log");
  constexpr int kSeeds = 6;
  std::vector<std::string> argv = {Binary(),  "bench", "--store",      store.string(),
                                   "--seeds", "1-6",   "--max-rounds", "0",
                                   "--jobs",  "1",     "--llm",        LlmSpec(log)};
  {
    std::istringstream common(kCommon);
    for (std::string word; common >> word;) argv.push_back(word);
  }
  const pid_t child = testing_support::StartWriter(argv, Path("killed.txt").string());
  testing_support::KillWhenStored(child, store, 2);
  if (HasFatalFailure()) return;

  std::set<eval::EpisodeKey> before;
  {
    auto opened = eval::ResultsStore::Open(store);
    ASSERT_TRUE(opened) << opened.error().ToString();
    EXPECT_EQ(*opened->IntegrityCheck(), "ok");
    before = *opened->DoneKeys();
  }
  ASSERT_GE(before.size(), 2u);
  ASSERT_LT(before.size(), static_cast<std::size_t>(kSeeds)) << "the run finished before the kill";
  fs::remove(log);

  std::string args = "bench --store " + store.string() + " --seeds 1-6 --max-rounds 0 --jobs 2 " +
                     kCommon + " --llm \"" + LlmSpec(log) + "\"";
  RunResult rerun = CliBenchRunRunCli(args);
  ASSERT_EQ(rerun.code, 0) << rerun.out << rerun.err;
  const std::size_t missing = kSeeds - before.size();
  EXPECT_THAT(rerun.out, StartsWith(fmt::format("bench: {} stored (", missing)));
  EXPECT_THAT(rerun.out, HasSubstr(fmt::format(", {} already in {}, 0 could not run\n",
                                               before.size(), store.string())));
  // Exactly the missing episodes asked the model (one planner call each without feedback).
  EXPECT_EQ(Lines(log, "\tplanner"), static_cast<int>(missing));
  auto opened = eval::ResultsStore::Open(store, /*read_only=*/true);
  ASSERT_TRUE(opened);
  EXPECT_EQ(*opened->Count(), kSeeds);
  for (const auto& key : before) {
    EXPECT_TRUE(*opened->IsDone(key)) << key.ToString();
  }
}

TEST_F(CliBenchRunTest, EpisodesThatCannotRunAreListedAndNotStored) {
  const fs::path store = Path("f.sqlite");
  // A provider that always fails: nothing about the method is learnt, so nothing is stored.
  RunResult r = CliBenchRunRunCli("bench " + kCommon + " --seeds 1-2 --max-rounds 0 --store " +
                                  store.string() + " --llm \"command:exit 7\"");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("bench: 0 stored (0 successful), 0 already in " + store.string() +
                               ", 2 could not run\n"));
  EXPECT_THAT(r.out, HasSubstr("Not stored (a rerun retries them):\n  line/instructflow/1: "));
  EXPECT_THAT(r.out, HasSubstr("\n  line/instructflow/2: "));
  // --max-errors stops starting episodes once that many could not run.
  RunResult capped =
      CliBenchRunRunCli("bench " + kCommon + " --seeds 1-3 --max-rounds 0 --max-errors 1 " +
                        "--store " + store.string() + " --llm \"command:exit 7\"");
  EXPECT_EQ(capped.code, 1);
  EXPECT_THAT(capped.out, HasSubstr(", 1 could not run\n"));
  EXPECT_THAT(capped.out, HasSubstr("\n2 episodes not started: --max-errors 1 was reached\n"));
  auto opened = eval::ResultsStore::Open(store, /*read_only=*/true);
  ASSERT_TRUE(opened);
  EXPECT_EQ(*opened->Count(), 0);
}

// A store records the configuration of its episodes: a rerun with another model or budget
// into it is refused (it would silently keep the old results), --store-config new refuses a
// store that holds episodes, and --store-config extend accepts an option the store lacks only.
TEST_F(CliBenchRunTest, ARunOfAnotherConfigurationIsRefusedByTheStore) {
  const fs::path store = Path("c.sqlite"), log = Path("calls.log");
  const std::string base = "bench " + kCommon + " --seeds 1 --store " + store.string();
  const std::string model = " --llm \"" + LlmSpec(log) + "\"";
  ASSERT_EQ(CliBenchRunRunCli(base + model).code, 0);
  const int calls = Lines(log, "");
  testing_support::ExpectOneLineError(
      CliBenchRunRunCli(
          "bench --tasks line --methods instructflow --budget 30 --no-cache --no-progress "
          "--seeds 1 --store " +
          store.string() + model),
      "the store holds episodes of another configuration (budget");
  testing_support::ExpectOneLineError(
      CliBenchRunRunCli(base + " --llm \"command:python3 " + kServer + " " + kFixture + " " +
                        Path("other.log").string() + "\""),
      "the store holds episodes of another configuration (llm");
  testing_support::ExpectOneLineError(CliBenchRunRunCli(base + " --store-config new" + model),
                                      "--store-config new: the store already holds 1 episode");
  testing_support::ExpectOneLineError(
      CliBenchRunRunCli(
          "bench --tasks line --methods instructflow --budget 30 --no-cache --no-progress "
          "--seeds 1 --store-config extend --store " +
          store.string() + model),
      "the store holds episodes of another configuration (budget");
  EXPECT_EQ(Lines(log, ""), calls);  // no refused run asked the model anything
  // the same configuration reruns nothing
  RunResult again = CliBenchRunRunCli(base + model);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_THAT(again.out, StartsWith("bench: 0 stored (0 successful), 1 already in "));
}

TEST_F(CliBenchRunTest, BadOptionsAreOneLineErrors) {
  const std::string store = " --store " + Path("b.sqlite").string() + " --llm command:true";
  testing_support::ExpectOneLineError(
      CliBenchRunRunCli("bench --tasks line --methods nosuch" + store), "nosuch");
  testing_support::ExpectOneLineError(
      CliBenchRunRunCli("bench --tasks nosuch --methods instructflow" + store), "nosuch");
  testing_support::ExpectOneLineError(
      CliBenchRunRunCli("bench --tasks line --methods instructflow --pose-noise -0.01" + store),
      "--pose-noise");
  testing_support::ExpectOneLineError(
      CliBenchRunRunCli("bench --tasks line --methods instructflow --feedback-noise wrong" + store),
      "wrong");
  testing_support::ExpectOneLineError(
      CliBenchRunRunCli("bench --tasks line --methods instructflow --shard 3/2" + store), "shard");
  testing_support::ExpectOneLineError(CliBenchRunRunCli("bench --tasks line" + store), "--methods");
  EXPECT_FALSE(fs::exists(Path("b.sqlite")));  // nothing is created on bad input
}

}  // namespace
}  // namespace ifl
