#include "eval/runner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>
#include <type_traits>

#include "eval/grid.h"
#include "test_records.h"

namespace ifl::eval {
namespace {

using testing::SyntheticRecord;
using testing::TempDir;

const Grid kGrid{{"pyramid", "line", "star"}, {"instructflow", "proc3s"}, {1, 2, 3, 4}};

TEST(Runner, RunsEveryEpisodeOnceAndResumeSkipsFinishedOnes) {
  TempDir dir;
  auto store = ResultsStore::Open(dir.path() / "r.sqlite");
  ASSERT_TRUE(store);
  // Pre-store three episodes, as if an earlier run had finished them.
  const auto keys = kGrid.Keys();
  for (int i : {0, 5, 17}) ASSERT_TRUE(store->InsertRecord(SyntheticRecord(keys[i])));

  std::mutex mutex;
  std::multiset<EpisodeKey> ran;
  auto run = [&](const EpisodeKey& key, const EpisodeEnv&) -> Result<Json> {
    std::lock_guard lock(mutex);
    ran.insert(key);
    return SyntheticRecord(key);
  };
  auto report = RunGrid(keys, *store, run, RunnerOptions{.jobs = 3, .progress = nullptr});
  ASSERT_TRUE(report) << report.error().ToString();
  EXPECT_EQ(report->skipped, 3);
  EXPECT_EQ(report->stored, 21);
  EXPECT_EQ(ran.size(), 21u);
  for (const auto& key : keys) {
    const bool pre = key == keys[0] || key == keys[5] || key == keys[17];
    EXPECT_EQ(ran.count(key), pre ? 0u : 1u) << key.ToString();
  }
  int successes = 0;
  for (const auto& key : keys) successes += SyntheticRecord(key)["success"].get<bool>();
  EXPECT_EQ(
      report->successes + 0, successes - [&] {
        int pre = 0;
        for (int i : {0, 5, 17}) pre += SyntheticRecord(keys[i])["success"].get<bool>();
        return pre;
      }());
  EXPECT_EQ(*store->Count(), 24);

  // A second run does nothing.
  ran.clear();
  auto second = RunGrid(keys, *store, run, RunnerOptions{.jobs = 2, .progress = nullptr});
  ASSERT_TRUE(second);
  EXPECT_EQ(second->skipped, 24);
  EXPECT_TRUE(ran.empty());
}

TEST(Runner, FailedEpisodesAreNotStoredAndAreRetriedLater) {
  TempDir dir;
  auto store = ResultsStore::Open(dir.path() / "r.sqlite");
  ASSERT_TRUE(store);
  const auto keys = kGrid.Keys();
  auto flaky = [&](const EpisodeKey& key, const EpisodeEnv&) -> Result<Json> {
    if (key.seed == 2) return MakeError(ErrorCode::kUnavailable, "server down");
    if (key.seed == 3 && key.task == "star") {
      Json wrong = SyntheticRecord(key);
      wrong["seed"] = 9;  // a record for another episode is a failure
      return wrong;
    }
    Json r = SyntheticRecord(key);
    r.erase("task");  // the runner fills in missing key fields
    return r;
  };
  auto report = RunGrid(keys, *store, flaky, RunnerOptions{.jobs = 2, .progress = nullptr});
  ASSERT_TRUE(report);
  EXPECT_EQ(report->failures.size(), 6u + 2u);
  EXPECT_TRUE(std::is_sorted(report->failures.begin(), report->failures.end(),
                             [](auto& a, auto& b) { return a.key < b.key; }));
  EXPECT_EQ(report->stored, 24 - 8);
  EXPECT_FALSE(*store->IsDone({"pyramid", "proc3s", 2}));
  EXPECT_TRUE(*store->IsDone({"pyramid", "proc3s", 1}));
  auto fixed = [&](const EpisodeKey& key, const EpisodeEnv&) -> Result<Json> {
    return SyntheticRecord(key);
  };
  auto retry = RunGrid(keys, *store, fixed, RunnerOptions{.jobs = 2, .progress = nullptr});
  ASSERT_TRUE(retry);
  EXPECT_EQ(retry->stored, 8);
  EXPECT_TRUE(retry->failures.empty());
  EXPECT_EQ(*store->Count(), 24);
}

TEST(Runner, NoiseConditionIsFilledInAndChecked) {
  TempDir dir;
  auto store = ResultsStore::Open(dir.path() / "r.sqlite");
  ASSERT_TRUE(store);
  Grid grid{{"pyramid"}, {"instructflow"}, {1, 2}};
  grid.conditions = {NoiseCondition{}, NoiseCondition{0.01, FeedbackNoise::kNone},
                     NoiseCondition{0.0, FeedbackNoise::kIncomplete}};
  // The method writes no "noise" except for seed 2 under feedback noise, where it claims the
  // wrong condition: that record is a failure, not stored under either key.
  auto run = [&](const EpisodeKey& key, const EpisodeEnv&) -> Result<Json> {
    Json r = SyntheticRecord(key);
    r.erase("noise");
    if (key.seed == 2 && key.noise.feedback == FeedbackNoise::kIncomplete) {
      r["noise"] = NoiseCondition{0.0, FeedbackNoise::kIncorrect}.ToJson();
    }
    return r;
  };
  auto report = RunGrid(grid.Keys(), *store, run, RunnerOptions{.jobs = 2, .progress = nullptr});
  ASSERT_TRUE(report) << report.error().ToString();
  EXPECT_EQ(report->stored, 5);
  ASSERT_EQ(report->failures.size(), 1u);
  EXPECT_EQ(report->failures[0].key.noise.feedback, FeedbackNoise::kIncomplete);
  EXPECT_NE(report->failures[0].error.ToString().find("feedback=incorrect"), std::string::npos)
      << report->failures[0].error.ToString();
  // Stored records of noisy keys carry the condition; clean ones stay without it.
  const EpisodeKey pose{"pyramid", "instructflow", 1, {0.01, FeedbackNoise::kNone}};
  EXPECT_EQ(*store->RecordText(pose), SyntheticRecord(pose).dump());
  auto clean = ParseJson(*store->RecordText({"pyramid", "instructflow", 1}), "clean");
  ASSERT_TRUE(clean);
  EXPECT_FALSE(clean->contains("noise"));
  auto again = RunGrid(grid.Keys(), *store, run, RunnerOptions{.jobs = 1, .progress = nullptr});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->skipped, 5);
}

TEST(Runner, LlmLimitBoundsConcurrentModelCalls) {
  TempDir dir;
  auto store = ResultsStore::Open(dir.path() / "r.sqlite");
  ASSERT_TRUE(store);
  std::atomic<int> in_flight{0}, peak{0}, peak_episodes{0}, episodes{0};
  auto run = [&](const EpisodeKey& key, const EpisodeEnv& env) -> Result<Json> {
    const int e = ++episodes;
    int seen = peak_episodes.load();
    while (e > seen && !peak_episodes.compare_exchange_weak(seen, e)) {
    }
    EXPECT_EQ(env.llm_limit->limit(), 2);
    for (int call = 0; call < 3; ++call) {
      auto permit = env.llm_limit->Acquire();
      const int now = ++in_flight;
      int p = peak.load();
      while (now > p && !peak.compare_exchange_weak(p, now)) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      --in_flight;
    }
    --episodes;
    return SyntheticRecord(key);
  };
  auto report = RunGrid(kGrid.Keys(), *store, run,
                        RunnerOptions{.jobs = 4, .llm_concurrency = 2, .progress = nullptr});
  ASSERT_TRUE(report);
  EXPECT_EQ(report->stored, 24);
  EXPECT_LE(peak.load(), 2);
  EXPECT_LE(peak_episodes.load(), 4);
}

// The runner's limit is core's one limiter, the type llm::LimitedProvider shares (the bench
// command wraps each episode's provider on it), and all episodes get the same one.
TEST(Runner, EveryEpisodeSharesOneCoreConcurrencyLimit) {
  static_assert(std::is_same_v<decltype(EpisodeEnv::llm_limit), ifl::ConcurrencyLimit*>);
  TempDir dir;
  auto store = ResultsStore::Open(dir.path() / "r.sqlite");
  ASSERT_TRUE(store);
  std::mutex mutex;
  std::set<const ConcurrencyLimit*> limits;
  auto run = [&](const EpisodeKey& key, const EpisodeEnv& env) -> Result<Json> {
    {
      std::lock_guard lock(mutex);
      limits.insert(env.llm_limit);
    }
    const auto permit = env.llm_limit->Acquire();
    return SyntheticRecord(key);
  };
  auto report = RunGrid(kGrid.Keys(), *store, run,
                        RunnerOptions{.jobs = 3, .llm_concurrency = 0, .progress = nullptr});
  ASSERT_TRUE(report);
  EXPECT_EQ(report->stored, 24);
  ASSERT_EQ(limits.size(), 1u);
  EXPECT_NE(*limits.begin(), nullptr);
}

}  // namespace
}  // namespace ifl::eval
