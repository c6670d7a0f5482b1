// Resume after a killed run: a child process writes episodes (clean and noisy conditions)
// into a store and is SIGKILLed mid-run; the store must open, pass integrity_check, hold only
// complete rows, and a resumed run must complete exactly the missing episodes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "eval/grid.h"
#include "eval/runner.h"
#include "store_kill_harness.h"
#include "test_records.h"

namespace ifl::eval {
namespace {

using testing::SyntheticRecord;
using testing::TempDir;

constexpr int kTasks = 8;
constexpr int kSeeds = 10;  // 8 tasks × 2 methods × 3 noise conditions × 10 seeds = 480

Grid WriterGrid() { return testing::WriterGrid(kTasks, kSeeds); }

void KillAndCheck(int kill_after_rows, int jobs) {
  TempDir dir;
  const auto path = dir.path() / "results.sqlite";
  const pid_t child =
      testing_support::StartWriter({IFL_STORE_WRITER, path.string(), std::to_string(kTasks),
                                    std::to_string(kSeeds), std::to_string(jobs)});
  testing_support::KillWhenStored(child, path, kill_after_rows);
  if (::testing::Test::HasFatalFailure()) return;

  auto store = ResultsStore::Open(path);
  ASSERT_TRUE(store) << store.error().ToString();
  EXPECT_EQ(*store->IntegrityCheck(), "ok");
  auto rows = store->All();
  ASSERT_TRUE(rows);
  const Grid grid = WriterGrid();
  const auto keys = grid.Keys();
  EXPECT_GE(rows->size(), static_cast<std::size_t>(kill_after_rows));
  EXPECT_LT(rows->size(), keys.size());
  // Every stored row is a complete, correct episode.
  std::set<EpisodeKey> before;
  for (const auto& row : *rows) {
    EXPECT_EQ(row.record, SyntheticRecord(row.summary.key).dump()) << row.summary.key.ToString();
    EXPECT_EQ(row.summary.success, SyntheticRecord(row.summary.key)["success"].get<bool>());
    before.insert(row.summary.key);
  }

  std::mutex mutex;
  std::multiset<EpisodeKey> ran;
  auto run = [&](const EpisodeKey& key, const EpisodeEnv&) -> Result<Json> {
    std::lock_guard lock(mutex);
    ran.insert(key);
    return SyntheticRecord(key);
  };
  auto report = RunGrid(keys, *store, run, RunnerOptions{.jobs = 2, .progress = nullptr});
  ASSERT_TRUE(report) << report.error().ToString();
  EXPECT_EQ(report->skipped, static_cast<int>(before.size()));
  EXPECT_EQ(report->conflicts, 0);
  for (const auto& key : keys) {
    EXPECT_EQ(ran.count(key), before.contains(key) ? 0u : 1u) << key.ToString();
  }
  // The killed run got into the noisy part of the grid too (keys are task-major, so every
  // task's first episodes include noisy ones once a few dozen are stored).
  if (kill_after_rows >= 15) {
    EXPECT_TRUE(std::any_of(before.begin(), before.end(),
                            [](const EpisodeKey& k) { return !k.noise.IsClean(); }));
  }
  EXPECT_EQ(*store->Count(), static_cast<long long>(keys.size()));
  EXPECT_EQ(*store->IntegrityCheck(), "ok");
}

TEST(KillResume, SigkillLosesOnlyEpisodesInFlightSingleJob) { KillAndCheck(15, 1); }

TEST(KillResume, SigkillLosesOnlyEpisodesInFlightParallel) { KillAndCheck(40, 4); }

TEST(KillResume, SigkillRightAfterStartLeavesAnOpenableStore) { KillAndCheck(1, 2); }

}  // namespace
}  // namespace ifl::eval
