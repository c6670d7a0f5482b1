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
#include <string_view>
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
  // The configuration of the runs whose episodes the store holds (StoreConfiguration below),
  // or nullopt when none was recorded (a new store, or one written before configurations).
  Result<std::optional<Json>> Configuration();
  // Records `configuration` (an object), replacing any recorded one.
  Status SetConfiguration(const Json& configuration);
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

// A store holds the episodes of one configuration: every option that changes results and is
// not part of the episode key (the model spec, budget, rounds, reasoning mode, twin, YCB
// meshes, the program version; the sampler is in the key), as one JSON object. A run of another
// configuration is refused, so a rerun with another model never silently keeps old results.
enum class StoreConfigMode {
  kMatch,   // the default: the store's recorded configuration must equal this run's (a store
            // without episodes takes this run's)
  kNew,     // the store must hold no episodes yet
  kExtend,  // as kMatch, but keys the recorded configuration lacks (options newer than the
            // store, or a store written before configurations) are added to it
};
Result<StoreConfigMode> ParseStoreConfigMode(std::string_view text);  // "match", "new", "extend"

// Checks `store` against `configuration` under `mode` and records the configuration when the
// store takes it. Errors are one line naming the differing options with both values.
Status AdoptConfiguration(ResultsStore& store, const Json& configuration, StoreConfigMode mode);

// "budget: the store has 0, this run 40; llm: ..." for the keys whose values differ (a key
// only `mine` has counts when `missing_differs`); empty when none. The labels name the sides.
std::string ConfigurationDifferences(const Json& stored, const Json& mine, bool missing_differs,
                                     std::string_view stored_label = "the store has",
                                     std::string_view mine_label = "this run");

// The configuration an episode record states: its "bench" object (a `bench` run's record) or
// its "run" object (`instructflow run`'s), the keys of the store configuration above, without the
// sampler (part of the key) and the resumed-answers count; an empty object for a record that
// states none (one written before records carried it).
Json RecordConfiguration(const Json& record);

// Checks the records of one `bench import` (`configurations[i]`, RecordConfiguration of the
// record file `files[i]`) against each other and against `store`: on every option both sides
// state, the values must be equal. A store without episodes takes the union of the records'
// configurations (when they state any). Errors are one line naming the differing options with
// both values; nothing is written then.
Status CheckRecordsConfiguration(const std::vector<Json>& configurations,
                                 const std::vector<std::string>& files);
Status AdoptImportConfiguration(ResultsStore& store, const std::vector<Json>& configurations,
                                const std::vector<std::string>& files);

struct MergeReport {
  long long inserted = 0;   // rows new to the output
  long long identical = 0;  // rows already present with the same record
  // Same key, different record: the kept one is the record whose JSON text is smallest
  // byte-wise (independent of input order); one line per conflict names both sources.
  std::vector<std::string> conflicts;
};

// Merges every row of `inputs` into `out` (created when absent). Inputs (and an existing
// output) of different configurations are refused before anything is written; the output
// records the common one. A conflict never aborts the
// merge. Deterministic: the same inputs in any order give the same output rows.
Result<MergeReport> MergeStores(const std::filesystem::path& out,
                                const std::vector<std::filesystem::path>& inputs);

}  // namespace ifl::eval
