#include "eval/results_store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "test_records.h"

namespace ifl::eval {
namespace {

using testing::SyntheticRecord;
using testing::TempDir;

Status Put(ResultsStore& store, const EpisodeKey& key) {
  auto r = store.InsertRecord(SyntheticRecord(key));
  if (!r) return std::unexpected(r.error());
  return {};
}

TEST(ResultsStore, InsertIsIdempotentAndFirstRecordWins) {
  TempDir dir;
  auto store = ResultsStore::Open(dir.path() / "r.sqlite");
  ASSERT_TRUE(store) << store.error().ToString();
  const EpisodeKey key{"pyramid", "instructflow", 3};
  EXPECT_FALSE(*store->IsDone(key));
  EXPECT_EQ(*store->InsertRecord(SyntheticRecord(key)), InsertOutcome::kInserted);
  EXPECT_TRUE(*store->IsDone(key));
  EXPECT_EQ(*store->InsertRecord(SyntheticRecord(key)), InsertOutcome::kIdentical);
  Json other = SyntheticRecord(key);
  other["success"] = !other["success"].get<bool>();
  EXPECT_EQ(*store->InsertRecord(other), InsertOutcome::kConflict);
  EXPECT_EQ(*store->Count(), 1);
  EXPECT_EQ(*store->RecordText(key), SyntheticRecord(key).dump());

  auto rows = store->All();
  ASSERT_TRUE(rows);
  ASSERT_EQ(rows->size(), 1u);
  const EpisodeSummary& s = rows->front().summary;
  EXPECT_EQ(s.key, key);
  EXPECT_EQ(s.feedback_rounds, 3);
  EXPECT_DOUBLE_EQ(*s.wall_seconds, 13.0);
  EXPECT_DOUBLE_EQ(*s.model_seconds, 5.5);
  EXPECT_EQ(*s.prompt_tokens, 3000);
  EXPECT_EQ(*s.ccsp_samples, 150);
  EXPECT_FALSE(rows->front().finished_at.empty());
  EXPECT_EQ(*store->IntegrityCheck(), "ok");
  EXPECT_FALSE(store->RecordText({"pyramid", "instructflow", 4}));
}

TEST(ResultsStore, NullMetricsRoundTripAsNotReported) {
  TempDir dir;
  auto store = ResultsStore::Open(dir.path() / "r.sqlite");
  ASSERT_TRUE(store);
  ASSERT_TRUE(store->InsertRecord(
      Json{{"task", "star"}, {"method", "cap"}, {"seed", 1}, {"success", true}}));
  auto rows = store->Summaries();
  ASSERT_TRUE(rows);
  EXPECT_FALSE(rows->front().wall_seconds.has_value());
  EXPECT_FALSE(rows->front().model_calls.has_value());
}

TEST(ResultsStore, UsesWalAndRecordsTheSchemaVersion) {
  TempDir dir;
  const auto path = dir.path() / "r.sqlite";
  {
    auto store = ResultsStore::Open(path);
    ASSERT_TRUE(store);
    EXPECT_EQ(store->SchemaVersion(), kStoreSchemaVersion);
    ASSERT_TRUE(Put(*store, {"a", "m", 1}));
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &st, nullptr);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)), "wal");
  sqlite3_finalize(st);
  // A store written by a newer build is refused, not misread.
  sqlite3_exec(db, "UPDATE schema_version SET version = 99", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  auto newer = ResultsStore::Open(path);
  ASSERT_FALSE(newer);
  EXPECT_NE(newer.error().message.find("newer"), std::string::npos);
}

TEST(ResultsStore, RefusesAForeignDatabase) {
  TempDir dir;
  const auto path = dir.path() / "other.sqlite";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE t(x)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_FALSE(ResultsStore::Open(path, /*read_only=*/true));
  EXPECT_FALSE(ResultsStore::Open(dir.path() / "missing.sqlite", /*read_only=*/true));
}

TEST(ResultsStore, MergeCombinesShardsAndResolvesConflictsDeterministically) {
  TempDir dir;
  const auto a = dir.path() / "a.sqlite", b = dir.path() / "b.sqlite";
  const EpisodeKey shared{"line", "proc3s", 2};
  Json variant = SyntheticRecord(shared);
  variant["metrics"]["wall_seconds"] = 99.0;
  {
    auto sa = ResultsStore::Open(a);
    auto sb = ResultsStore::Open(b);
    ASSERT_TRUE(sa && sb);
    ASSERT_TRUE(Put(*sa, {"line", "proc3s", 1}));
    ASSERT_TRUE(Put(*sa, shared));
    ASSERT_TRUE(Put(*sa, {"star", "cap", 4}));  // identical in both
    ASSERT_TRUE(Put(*sb, {"star", "cap", 4}));
    ASSERT_TRUE(Put(*sb, {"line", "proc3s", 3}));
    ASSERT_TRUE(sb->InsertRecord(variant));
  }
  auto ab = MergeStores(dir.path() / "ab.sqlite", {a, b});
  auto ba = MergeStores(dir.path() / "ba.sqlite", {b, a});
  ASSERT_TRUE(ab) << ab.error().ToString();
  ASSERT_TRUE(ba) << ba.error().ToString();
  EXPECT_EQ(ab->inserted, 4);
  EXPECT_EQ(ab->identical, 1);
  ASSERT_EQ(ab->conflicts.size(), 1u);
  EXPECT_NE(ab->conflicts[0].find("line/proc3s/2"), std::string::npos);
  EXPECT_EQ(ba->conflicts.size(), 1u);
  // The same rows whatever the input order.
  auto out_ab = ResultsStore::Open(dir.path() / "ab.sqlite", true);
  auto out_ba = ResultsStore::Open(dir.path() / "ba.sqlite", true);
  ASSERT_TRUE(out_ab && out_ba);
  auto rows_ab = out_ab->All();
  auto rows_ba = out_ba->All();
  ASSERT_EQ(rows_ab->size(), 4u);
  ASSERT_EQ(rows_ba->size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ((*rows_ab)[i].summary.key, (*rows_ba)[i].summary.key);
    EXPECT_EQ((*rows_ab)[i].record, (*rows_ba)[i].record);
  }
  const std::string kept = *out_ab->RecordText(shared);
  EXPECT_EQ(kept, std::min(SyntheticRecord(shared).dump(), variant.dump()));
  // The merge summary columns follow the kept record.
  for (const auto& row : *rows_ab) {
    if (row.summary.key == shared) {
      EXPECT_DOUBLE_EQ(*row.summary.wall_seconds,
                       ParseJson(kept, "kept")->at("metrics").at("wall_seconds").get<double>());
    }
  }
  // Re-merging is a no-op; merging into an input is refused.
  auto again = MergeStores(dir.path() / "ab.sqlite", {a, b});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->inserted, 0);
  EXPECT_FALSE(MergeStores(a, {a, b}));
  EXPECT_FALSE(MergeStores(dir.path() / "c.sqlite", {dir.path() / "nope.sqlite"}));
}

}  // namespace
}  // namespace ifl::eval
