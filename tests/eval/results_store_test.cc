#include "eval/results_store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <set>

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
  EXPECT_FALSE(ResultsStore::Open(path, /*read_only=*/true));
}

TEST(ResultsStore, NoiseConditionsAreSeparateEpisodes) {
  TempDir dir;
  auto store = ResultsStore::Open(dir.path() / "r.sqlite");
  ASSERT_TRUE(store) << store.error().ToString();
  const EpisodeKey clean{"pyramid", "instructflow", 3};
  const EpisodeKey pose{"pyramid", "instructflow", 3, {0.01, FeedbackNoise::kNone}};
  const EpisodeKey wrong{"pyramid", "instructflow", 3, {0.0, FeedbackNoise::kIncorrect}};
  const EpisodeKey both{"pyramid", "instructflow", 3, {0.02, FeedbackNoise::kIncomplete}};
  for (const auto& key : {both, wrong, pose}) ASSERT_TRUE(Put(*store, key));
  EXPECT_FALSE(*store->IsDone(clean));
  EXPECT_FALSE(*store->IsDone({"pyramid", "instructflow", 3, {0.005, FeedbackNoise::kNone}}));
  ASSERT_TRUE(Put(*store, clean));
  EXPECT_EQ(*store->Count(), 4);
  for (const auto& key : {clean, pose, wrong, both}) {
    EXPECT_TRUE(*store->IsDone(key)) << key.ToString();
    EXPECT_EQ(*store->RecordText(key), SyntheticRecord(key).dump()) << key.ToString();
  }
  EXPECT_EQ(*store->DoneKeys(), (std::set<EpisodeKey>{clean, pose, wrong, both}));
  // Key order: the clean condition first, then by sigma, then by feedback kind.
  auto rows = store->All();
  ASSERT_TRUE(rows);
  ASSERT_EQ(rows->size(), 4u);
  EXPECT_EQ((*rows)[0].summary.key, clean);
  EXPECT_EQ((*rows)[1].summary.key, wrong);
  EXPECT_EQ((*rows)[2].summary.key, pose);
  EXPECT_EQ((*rows)[3].summary.key, both);
  EXPECT_EQ(pose.ToString(), "pyramid/instructflow/3@pose=0.01");
  EXPECT_EQ(both.ToString(), "pyramid/instructflow/3@pose=0.02,feedback=incomplete");
  // The same key from another record is a conflict; a record's key includes its noise.
  Json other = SyntheticRecord(pose);
  other["success"] = !other["success"].get<bool>();
  EXPECT_EQ(*store->InsertRecord(other), InsertOutcome::kConflict);
}

// The version-1 schema (before the noise condition), as the previous build wrote it.
constexpr const char* kVersion1Schema = R"sql(
CREATE TABLE schema_version (version INTEGER NOT NULL);
INSERT INTO schema_version VALUES (1);
CREATE TABLE episodes (
  task TEXT NOT NULL, method TEXT NOT NULL, seed INTEGER NOT NULL,
  success INTEGER NOT NULL CHECK (success IN (0, 1)), feedback_rounds INTEGER NOT NULL,
  wall_seconds REAL, model_seconds REAL, model_calls INTEGER, prompt_tokens INTEGER,
  completion_tokens INTEGER, ccsp_samples INTEGER, ccsp_seconds REAL,
  record TEXT NOT NULL, finished_at TEXT NOT NULL, PRIMARY KEY (task, method, seed));
INSERT INTO episodes VALUES ('line', 'proc3s', 2, 1, 3, 12.0, 5.0, 4, 2000, 200, 100, 0.5,
  '{"method":"proc3s","seed":2,"success":true,"task":"line"}', '2026-12-01T10:00:00Z');
INSERT INTO episodes VALUES ('star', 'cap', 1, 0, 0, NULL, NULL, NULL, NULL, NULL, NULL, NULL,
  '{"method":"cap","seed":1,"success":false,"task":"star"}', '2026-12-01T10:01:00Z');
)sql";

int RawVersion(const std::filesystem::path& path) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "SELECT version FROM schema_version", -1, &st, nullptr);
  const int version = sqlite3_step(st) == SQLITE_ROW ? sqlite3_column_int(st, 0) : -1;
  sqlite3_finalize(st);
  sqlite3_close(db);
  return version;
}

TEST(ResultsStore, AVersion1StoreIsReadReadOnlyAndMigratedOnWrite) {
  TempDir dir;
  const auto path = dir.path() / "v1.sqlite";
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, kVersion1Schema, nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  const EpisodeKey line{"line", "proc3s", 2}, star{"star", "cap", 1};
  {
    // Read-only: every row reads as a clean episode; the file is not changed.
    auto old = ResultsStore::Open(path, /*read_only=*/true);
    ASSERT_TRUE(old) << old.error().ToString();
    EXPECT_EQ(old->SchemaVersion(), 1);
    auto rows = old->All();
    ASSERT_TRUE(rows) << rows.error().ToString();
    ASSERT_EQ(rows->size(), 2u);
    EXPECT_EQ((*rows)[0].summary.key, line);
    EXPECT_EQ((*rows)[0].summary.feedback_rounds, 3);
    EXPECT_DOUBLE_EQ(*(*rows)[0].summary.wall_seconds, 12.0);
    EXPECT_TRUE(*old->IsDone(star));
    EXPECT_EQ(*old->DoneKeys(), (std::set<EpisodeKey>{line, star}));
  }
  EXPECT_EQ(RawVersion(path), 1);
  // A merge reads version-1 inputs as they are.
  auto merged = MergeStores(dir.path() / "merged.sqlite", {path});
  ASSERT_TRUE(merged) << merged.error().ToString();
  EXPECT_EQ(merged->inserted, 2);
  EXPECT_EQ(RawVersion(path), 1);
  {
    // Read-write: migrated in place, rows and their finished_at kept.
    auto store = ResultsStore::Open(path);
    ASSERT_TRUE(store) << store.error().ToString();
    EXPECT_EQ(store->SchemaVersion(), kStoreSchemaVersion);
    auto rows = store->All();
    ASSERT_TRUE(rows);
    ASSERT_EQ(rows->size(), 2u);
    EXPECT_EQ((*rows)[1].summary.key, star);
    EXPECT_EQ((*rows)[1].finished_at, "2026-12-01T10:01:00Z");
    EXPECT_FALSE((*rows)[1].summary.wall_seconds.has_value());
    // The noisy run of a stored clean episode is a new episode.
    const EpisodeKey noisy{"line", "proc3s", 2, {0.01, FeedbackNoise::kNone}};
    EXPECT_FALSE(*store->IsDone(noisy));
    EXPECT_EQ(*store->InsertRecord(SyntheticRecord(noisy)), InsertOutcome::kInserted);
    EXPECT_EQ(*store->Count(), 3);
    EXPECT_EQ(*store->IntegrityCheck(), "ok");
  }
  EXPECT_EQ(RawVersion(path), kStoreSchemaVersion);
  auto reopened = ResultsStore::Open(path, /*read_only=*/true);
  ASSERT_TRUE(reopened);
  EXPECT_EQ(*reopened->Count(), 3);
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
    // The noisy twin of the conflicting episode is another episode, in neither conflict.
    ASSERT_TRUE(Put(*sb, {"line", "proc3s", 2, {0.0, FeedbackNoise::kIncorrect}}));
  }
  auto ab = MergeStores(dir.path() / "ab.sqlite", {a, b});
  auto ba = MergeStores(dir.path() / "ba.sqlite", {b, a});
  ASSERT_TRUE(ab) << ab.error().ToString();
  ASSERT_TRUE(ba) << ba.error().ToString();
  EXPECT_EQ(ab->inserted, 5);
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
  ASSERT_EQ(rows_ab->size(), 5u);
  ASSERT_EQ(rows_ba->size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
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
  // A failed merge leaves no output store behind: an input that is not a store at all.
  const auto junk = dir.path() / "junk.sqlite";
  std::ofstream(junk) << "this is not an SQLite database, just text long enough to look like one"
                      << std::string(200, '.');
  EXPECT_FALSE(MergeStores(dir.path() / "d.sqlite", {a, junk}));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "d.sqlite"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "d.sqlite-wal"));
  // ... and an existing output is kept as it was.
  EXPECT_FALSE(MergeStores(dir.path() / "ab.sqlite", {junk}));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "ab.sqlite"));
}

}  // namespace
}  // namespace ifl::eval
