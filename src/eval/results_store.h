// The benchmark results store: one SQLite database (WAL journal, synchronous=FULL), one row
// per finished episode holding its metrics and the full episode record. Inserting is
// idempotent, `IsDone` drives resume, and `MergeStores` combines the stores of several shards.
// Each episode is written in its own transaction, so a SIGKILL loses at most the episodes in
// flight. Thread-safe: one connection guarded by a mutex.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"
#include "eval/episode_key.h"
#include "eval/episode_summary.h"

struct sqlite3;

namespace ifl::eval {

// The schema this build writes. Version 2 added the noise condition to the episode key
// (columns pose_noise, feedback_noise). Opening a version-1 store read-write migrates it in
// one transaction (its episodes are clean); read-only, it is read as clean episodes without
// being changed. A store with a newer version is refused.
inline constexpr int kStoreSchemaVersion = 2;

struct StoredEpisode {
  EpisodeSummary summary;
  std::string record;       // the episode record, as JSON text
  std::string finished_at;  // UTC, ISO 8601
};

enum class InsertOutcome {
  kInserted,   // a new row
  kIdentical,  // the key was stored already with the same record
  kConflict,   // the key was stored already with a different record; the stored one is kept
  kReplaced,   // kKeepSmallest: the stored record was different and larger; the new one is kept
};

// What Insert does when the key is stored already with a different record.
enum class OnConflict {
  kKeepStored,    // keep the stored record (the grid runner: the first finished episode wins)
  kKeepSmallest,  // keep the record whose JSON text is smallest byte-wise, as MergeStores
                  // does: the kept records do not depend on the order of the inserts
};

class ResultsStore {
 public:
  // Opens (creating when absent, unless read_only) the store at `path` and checks its schema.
  static Result<ResultsStore> Open(const std::filesystem::path& path, bool read_only = false);

  ResultsStore(ResultsStore&&) noexcept;
  ResultsStore& operator=(ResultsStore&&) noexcept;
  ~ResultsStore();

  // Stores a finished episode in one transaction. The key comes from `summary`.
  Result<InsertOutcome> Insert(const EpisodeSummary& summary, const Json& record,
                               OnConflict on_conflict = OnConflict::kKeepStored);
  // Parses `record` and stores it (the record's own task/method/seed are the key).
  Result<InsertOutcome> InsertRecord(const Json& record);

  Result<bool> IsDone(const EpisodeKey& key);
  Result<std::set<EpisodeKey>> DoneKeys();
  Result<long long> Count();
  // Every stored episode in key order.
  Result<std::vector<StoredEpisode>> All();
  Result<std::vector<EpisodeSummary>> Summaries();
  // The record text of `key` (kNotFound when absent), or nullopt when absent.
  Result<std::string> RecordText(const EpisodeKey& key);
  Result<std::optional<std::string>> FindRecord(const EpisodeKey& key);
  // Writes `row` as given (replacing any row with its key), keeping its finished_at; for merge.
  Status Upsert(const StoredEpisode& row);
  // PRAGMA integrity_check; "ok" on a sound database.
  Result<std::string> IntegrityCheck();
  int SchemaVersion() const { return schema_version_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  ResultsStore() = default;
  Status Exec(const char* sql);
  Status Init(bool read_only);

  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
  int schema_version_ = 0;
  std::unique_ptr<std::mutex> mutex_ = std::make_unique<std::mutex>();
};

struct MergeReport {
  long long inserted = 0;   // rows new to the output
  long long identical = 0;  // rows already present with the same record
  // Same key, different record: the kept one is the record whose JSON text is smallest
  // byte-wise (independent of input order); one line per conflict names both sources.
  std::vector<std::string> conflicts;
};

// Merges every row of `inputs` into `out` (created when absent). A conflict never aborts the
// merge. Deterministic: the same inputs in any order give the same output rows.
Result<MergeReport> MergeStores(const std::filesystem::path& out,
                                const std::vector<std::filesystem::path>& inputs);

}  // namespace ifl::eval
