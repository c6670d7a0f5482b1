#include "eval/results_store.h"

#include <fmt/core.h>
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>

#include "core/check.h"

namespace ifl::eval {

namespace {

// Episodes take seconds to minutes each, so one fsync per commit costs nothing measurable.
// WAL with synchronous=NORMAL already survives a SIGKILL of the writer (a commit is in the
// WAL file before sqlite3_step returns); FULL additionally keeps the last commits across a
// power cut or an OS crash, which matters when a benchmark runs for hours.
constexpr const char* kPragmas =
    "PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL; PRAGMA foreign_keys=ON;";

// The episodes table of schema version 2: the key is (task, method, seed, pose_noise,
// feedback_noise). `{}` is the table name (the migration builds the new table beside the old).
constexpr const char* kEpisodesTable = R"sql(
CREATE TABLE IF NOT EXISTS {} (
  task TEXT NOT NULL,
  method TEXT NOT NULL,
  seed INTEGER NOT NULL,
  pose_noise REAL NOT NULL DEFAULT 0 CHECK (pose_noise >= 0),
  feedback_noise TEXT NOT NULL DEFAULT 'none'
    CHECK (feedback_noise IN ('none', 'incorrect', 'incomplete')),
  success INTEGER NOT NULL CHECK (success IN (0, 1)),
  feedback_rounds INTEGER NOT NULL,
  wall_seconds REAL,
  model_seconds REAL,
  model_calls INTEGER,
  prompt_tokens INTEGER,
  completion_tokens INTEGER,
  ccsp_samples INTEGER,
  ccsp_seconds REAL,
  record TEXT NOT NULL,
  finished_at TEXT NOT NULL,
  PRIMARY KEY (task, method, seed, pose_noise, feedback_noise)
);
)sql";

// Version 1 -> 2: the noise columns join the key. SQLite cannot change a primary key in
// place, so the rows are copied into a new table (every version-1 episode is clean), inside
// the caller's transaction: an interrupted migration leaves the version-1 store as it was.
constexpr const char* kMigrateV1 = R"sql(
INSERT INTO episodes_v2
  SELECT task, method, seed, 0.0, 'none', success, feedback_rounds, wall_seconds,
         model_seconds, model_calls, prompt_tokens, completion_tokens, ccsp_samples,
         ccsp_seconds, record, finished_at
  FROM episodes;
DROP TABLE episodes;
ALTER TABLE episodes_v2 RENAME TO episodes;
UPDATE schema_version SET version = 2;
)sql";

// A read-only connection cannot migrate: a temporary view with the version-2 columns shadows
// the version-1 table (unqualified names resolve in `temp` first), so every query works.
constexpr const char* kV1View = R"sql(
CREATE TEMP VIEW episodes AS
  SELECT task, method, seed, 0.0 AS pose_noise, 'none' AS feedback_noise, success,
         feedback_rounds, wall_seconds, model_seconds, model_calls, prompt_tokens,
         completion_tokens, ccsp_samples, ccsp_seconds, record, finished_at
  FROM main.episodes;
)sql";

constexpr const char* kConfigurationTable =
    "CREATE TABLE IF NOT EXISTS configuration (id INTEGER PRIMARY KEY CHECK (id = 1), json TEXT "
    "NOT NULL)";

std::string SqliteMessage(sqlite3* db) { return db ? sqlite3_errmsg(db) : "out of memory"; }

// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    rc_ = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Status Prepared(std::string_view what) const {
    if (rc_ == SQLITE_OK) return {};
    return MakeError(ErrorCode::kIo, fmt::format("{}: {}", what, SqliteMessage(db_)));
  }
  void Bind(int i, std::string_view v) {
    sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
  }
  void Bind(int i, long long v) { sqlite3_bind_int64(stmt_, i, v); }
  void Bind(int i, int v) { sqlite3_bind_int64(stmt_, i, v); }
  void Bind(int i, double v) { sqlite3_bind_double(stmt_, i, v); }
  template <typename T>
  void Bind(int i, const std::optional<T>& v) {
    if (v) {
      Bind(i, *v);
    } else {
      sqlite3_bind_null(stmt_, i);
    }
  }
  int Step() { return sqlite3_step(stmt_); }
  std::string Text(int col) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col)))
             : std::string();
  }
  long long Int(int col) const { return sqlite3_column_int64(stmt_, col); }
  bool IsNull(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
  std::optional<double> OptDouble(int col) const {
    if (IsNull(col)) return std::nullopt;
    return sqlite3_column_double(stmt_, col);
  }
  std::optional<long long> OptInt(int col) const {
    if (IsNull(col)) return std::nullopt;
    return Int(col);
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  int rc_ = SQLITE_OK;
};

std::string NowUtc() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

constexpr const char* kSelectColumns =
    "SELECT task, method, seed, pose_noise, feedback_noise, success, feedback_rounds, "
    "wall_seconds, model_seconds, model_calls, prompt_tokens, completion_tokens, ccsp_samples, "
    "ccsp_seconds, record, finished_at FROM episodes";
constexpr const char* kKeyOrder = " ORDER BY task, method, seed, pose_noise, feedback_noise";

// The key in columns 0..4 of `st`.
Result<EpisodeKey> ReadKey(const Statement& st) {
  EpisodeKey key{st.Text(0), st.Text(1), static_cast<int>(st.Int(2))};
  key.noise.pose_sigma = st.OptDouble(3).value_or(0.0);
  auto feedback = ParseFeedbackNoise(st.Text(4));
  if (!feedback) {
    return MakeError(ErrorCode::kParse,
                     fmt::format("episode {}: {}", key.ToString(), feedback.error().message));
  }
  key.noise.feedback = *feedback;
  return key;
}

Result<StoredEpisode> ReadRow(const Statement& st) {
  StoredEpisode e;
  EpisodeSummary& s = e.summary;
  IFL_ASSIGN_OR_RETURN(s.key, ReadKey(st));
  s.success = st.Int(5) != 0;
  s.feedback_rounds = static_cast<int>(st.Int(6));
  s.wall_seconds = st.OptDouble(7);
  s.model_seconds = st.OptDouble(8);
  if (auto calls = st.OptInt(9)) s.model_calls = static_cast<int>(*calls);
  s.prompt_tokens = st.OptInt(10);
  s.completion_tokens = st.OptInt(11);
  s.ccsp_samples = st.OptInt(12);
  s.ccsp_seconds = st.OptDouble(13);
  e.record = st.Text(14);
  e.finished_at = st.Text(15);
  // The goal-check agreement is not a column: read from the records that have both verdicts.
  if (e.record.find("\"verdicts\"") != std::string::npos) {
    if (auto record = ParseJson(e.record, "stored record"); record) CountGoalVerdicts(*record, s);
  }
  return e;
}

void BindKey(Statement& st, const EpisodeKey& key) {
  st.Bind(1, key.task);
  st.Bind(2, key.method);
  st.Bind(3, key.seed);
  st.Bind(4, key.noise.pose_sigma);
  st.Bind(5, ToString(key.noise.feedback));
}

// Writes one row (INSERT OR REPLACE when `replace`), inside the caller's transaction.
Status WriteRow(sqlite3* db, const EpisodeSummary& s, std::string_view record,
                std::string_view finished_at, bool replace) {
  Statement st(db, replace ? "INSERT OR REPLACE INTO episodes VALUES "
                             "(?1,?2,?3,?4,?5,?6,?7,?8,?9,?10,?11,?12,?13,?14,?15,?16)"
                           : "INSERT INTO episodes VALUES "
                             "(?1,?2,?3,?4,?5,?6,?7,?8,?9,?10,?11,?12,?13,?14,?15,?16)");
  IFL_TRY(st.Prepared("preparing the episode insert"));
  BindKey(st, s.key);
  st.Bind(6, s.success ? 1 : 0);
  st.Bind(7, s.feedback_rounds);
  st.Bind(8, s.wall_seconds);
  st.Bind(9, s.model_seconds);
  st.Bind(10, s.model_calls);
  st.Bind(11, s.prompt_tokens);
  st.Bind(12, s.completion_tokens);
  st.Bind(13, s.ccsp_samples);
  st.Bind(14, s.ccsp_seconds);
  st.Bind(15, record);
  st.Bind(16, finished_at);
  if (st.Step() != SQLITE_DONE) {
    return MakeError(ErrorCode::kIo,
                     fmt::format("storing episode {}: {}", s.key.ToString(), SqliteMessage(db)));
  }
  return {};
}

// The stored record of `key`, or nullopt.
Result<std::optional<std::string>> StoredRecord(sqlite3* db, const EpisodeKey& key) {
  Statement st(db,
               "SELECT record FROM episodes WHERE task=?1 AND method=?2 AND seed=?3 AND "
               "pose_noise=?4 AND feedback_noise=?5");
  IFL_TRY(st.Prepared("preparing the record lookup"));
  BindKey(st, key);
  const int rc = st.Step();
  if (rc == SQLITE_ROW) return std::optional<std::string>(st.Text(0));
  if (rc == SQLITE_DONE) return std::optional<std::string>();
  return MakeError(ErrorCode::kIo,
                   fmt::format("reading {}: {}", key.ToString(), SqliteMessage(db)));
}

}  // namespace

Result<ResultsStore> ResultsStore::Open(const std::filesystem::path& path, bool read_only) {
  ResultsStore store;
  store.path_ = path;
  const int flags = read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  const int rc = sqlite3_open_v2(path.c_str(), &store.db_, flags | SQLITE_OPEN_FULLMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    return MakeError(ErrorCode::kIo,
                     fmt::format("cannot open the results store: {}", SqliteMessage(store.db_)),
                     path.string());
  }
  sqlite3_busy_timeout(store.db_, 10000);
  if (auto st = store.Init(read_only); !st) {
    return std::unexpected(st.error().WithContext(path.string()));
  }
  return store;
}

Result<std::optional<Json>> ResultsStore::Configuration() {
  std::lock_guard lock(*mutex_);
  {
    Statement exists(db_,
                     "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = "
                     "'configuration'");
    IFL_TRY(exists.Prepared("reading the store configuration"));
    if (exists.Step() != SQLITE_ROW || exists.Int(0) == 0) return std::optional<Json>();
  }
  Statement st(db_, "SELECT json FROM configuration WHERE id = 1");
  IFL_TRY(st.Prepared("reading the store configuration"));
  if (st.Step() != SQLITE_ROW) return std::optional<Json>();
  IFL_ASSIGN_OR_RETURN(Json j, ParseJson(st.Text(0), path_.string() + ":configuration"));
  return std::optional<Json>(std::move(j));
}

Status ResultsStore::SetConfiguration(const Json& configuration) {
  IFL_CHECK(configuration.is_object(), "a store configuration is a JSON object");
  std::lock_guard lock(*mutex_);
  IFL_TRY(Exec(kConfigurationTable));
  Statement st(db_, "INSERT OR REPLACE INTO configuration (id, json) VALUES (1, ?)");
  IFL_TRY(st.Prepared("writing the store configuration"));
  st.Bind(1, configuration.dump());
  if (st.Step() != SQLITE_DONE)
    return MakeError(ErrorCode::kIo, SqliteMessage(db_), path_.string());
  return {};
}

Status ResultsStore::Exec(const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    std::string text = message ? message : SqliteMessage(db_);
    sqlite3_free(message);
    return MakeError(ErrorCode::kIo, text);
  }
  return {};
}

Status ResultsStore::Init(bool read_only) {
  if (!read_only) {
    IFL_TRY(Exec(kPragmas));
    IFL_TRY(Exec("BEGIN IMMEDIATE"));
    auto created = [&]() -> Status {
      IFL_TRY(Exec("CREATE TABLE IF NOT EXISTS schema_version (version INTEGER NOT NULL)"));
      long long rows = 0, stored = 0;
      {
        // Finalised before any DDL below: an open statement would lock the tables.
        Statement version(db_, "SELECT COUNT(*), MAX(version) FROM schema_version");
        IFL_TRY(version.Prepared("reading the schema version"));
        if (version.Step() != SQLITE_ROW) return MakeError(ErrorCode::kIo, SqliteMessage(db_));
        rows = version.Int(0);
        stored = version.Int(1);
      }
      IFL_TRY(Exec(kConfigurationTable));
      if (rows == 0) {
        // A new store (or an empty version table, which only a new store has).
        IFL_TRY(Exec(fmt::format(kEpisodesTable, "episodes").c_str()));
        return Exec(
            fmt::format("INSERT INTO schema_version VALUES ({})", kStoreSchemaVersion).c_str());
      }
      if (stored == 1) {
        IFL_TRY(Exec(fmt::format(kEpisodesTable, "episodes_v2").c_str()));
        IFL_TRY(Exec(kMigrateV1));
      }
      return {};
    }();
    if (!created) {
      (void)Exec("ROLLBACK");
      return created;
    }
    IFL_TRY(Exec("COMMIT"));
  }
  Statement version(db_, "SELECT MAX(version) FROM schema_version");
  if (!version.Prepared("")) {
    return MakeError(ErrorCode::kParse, "not a results store (no schema_version table)");
  }
  if (version.Step() != SQLITE_ROW || version.IsNull(0)) {
    return MakeError(ErrorCode::kParse, "not a results store (empty schema_version table)");
  }
  schema_version_ = static_cast<int>(version.Int(0));
  if (schema_version_ > kStoreSchemaVersion) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("store schema version {} is newer than this build's {}: use a "
                                 "newer instructflow to read it",
                                 schema_version_, kStoreSchemaVersion));
  }
  if (schema_version_ < 1) {
    return MakeError(ErrorCode::kParse,
                     fmt::format("unknown store schema version {}", schema_version_));
  }
  if (schema_version_ == 1) {
    // Only a read-only connection gets here (a writable one migrated above).
    IFL_TRY(Exec(kV1View));
  }
  return {};
}

ResultsStore::ResultsStore(ResultsStore&& other) noexcept
    : path_(std::move(other.path_)),
      db_(std::exchange(other.db_, nullptr)),
      schema_version_(other.schema_version_),
      mutex_(std::move(other.mutex_)) {}

ResultsStore& ResultsStore::operator=(ResultsStore&& other) noexcept {
  if (this != &other) {
    if (db_) sqlite3_close_v2(db_);
    path_ = std::move(other.path_);
    db_ = std::exchange(other.db_, nullptr);
    schema_version_ = other.schema_version_;
    mutex_ = std::move(other.mutex_);
  }
  return *this;
}

ResultsStore::~ResultsStore() {
  if (db_) sqlite3_close_v2(db_);
}

Result<InsertOutcome> ResultsStore::Insert(const EpisodeSummary& summary, const Json& record,
                                           OnConflict on_conflict) {
  const std::string text = record.dump();
  std::lock_guard lock(*mutex_);
  IFL_TRY(Exec("BEGIN IMMEDIATE"));
  auto outcome = [&]() -> Result<InsertOutcome> {
    IFL_ASSIGN_OR_RETURN(auto stored, StoredRecord(db_, summary.key));
    if (stored && *stored == text) return InsertOutcome::kIdentical;
    if (stored && (on_conflict == OnConflict::kKeepStored || !(text < *stored))) {
      return InsertOutcome::kConflict;
    }
    IFL_TRY(WriteRow(db_, summary, text, NowUtc(), /*replace=*/stored.has_value()));
    return stored ? InsertOutcome::kReplaced : InsertOutcome::kInserted;
  }();
  if (!outcome) {
    (void)Exec("ROLLBACK");
    return outcome;
  }
  IFL_TRY(Exec("COMMIT"));
  return outcome;
}

Result<InsertOutcome> ResultsStore::InsertRecord(const Json& record) {
  IFL_ASSIGN_OR_RETURN(auto summary, SummaryFromRecord(record));
  return Insert(summary, record);
}

Result<bool> ResultsStore::IsDone(const EpisodeKey& key) {
  std::lock_guard lock(*mutex_);
  IFL_ASSIGN_OR_RETURN(auto stored, StoredRecord(db_, key));
  return stored.has_value();
}

Result<std::set<EpisodeKey>> ResultsStore::DoneKeys() {
  std::lock_guard lock(*mutex_);
  Statement st(db_, "SELECT task, method, seed, pose_noise, feedback_noise FROM episodes");
  IFL_TRY(st.Prepared("listing episodes"));
  std::set<EpisodeKey> keys;
  int rc;
  while ((rc = st.Step()) == SQLITE_ROW) {
    IFL_ASSIGN_OR_RETURN(auto key, ReadKey(st));
    keys.insert(std::move(key));
  }
  if (rc != SQLITE_DONE) return MakeError(ErrorCode::kIo, SqliteMessage(db_), path_.string());
  return keys;
}

Result<long long> ResultsStore::Count() {
  std::lock_guard lock(*mutex_);
  Statement st(db_, "SELECT COUNT(*) FROM episodes");
  IFL_TRY(st.Prepared("counting episodes"));
  if (st.Step() != SQLITE_ROW) return MakeError(ErrorCode::kIo, SqliteMessage(db_));
  return st.Int(0);
}

Result<std::vector<StoredEpisode>> ResultsStore::All() {
  std::lock_guard lock(*mutex_);
  const std::string sql = std::string(kSelectColumns) + kKeyOrder;
  Statement st(db_, sql.c_str());
  IFL_TRY(st.Prepared("listing episodes"));
  std::vector<StoredEpisode> rows;
  int rc;
  while ((rc = st.Step()) == SQLITE_ROW) {
    IFL_ASSIGN_OR_RETURN(auto row, ReadRow(st));
    rows.push_back(std::move(row));
  }
  if (rc != SQLITE_DONE) return MakeError(ErrorCode::kIo, SqliteMessage(db_), path_.string());
  // SQL sorts feedback_noise as text; key order has the clean condition first.
  std::stable_sort(rows.begin(), rows.end(), [](const StoredEpisode& a, const StoredEpisode& b) {
    return a.summary.key < b.summary.key;
  });
  return rows;
}

Result<std::vector<EpisodeSummary>> ResultsStore::Summaries() {
  IFL_ASSIGN_OR_RETURN(auto rows, All());
  std::vector<EpisodeSummary> out;
  out.reserve(rows.size());
  for (auto& r : rows) out.push_back(std::move(r.summary));
  return out;
}

Result<std::string> ResultsStore::RecordText(const EpisodeKey& key) {
  IFL_ASSIGN_OR_RETURN(auto stored, FindRecord(key));
  if (!stored) return MakeError(ErrorCode::kNotFound, "no episode " + key.ToString());
  return *stored;
}

Result<std::string> ResultsStore::IntegrityCheck() {
  std::lock_guard lock(*mutex_);
  Statement st(db_, "PRAGMA integrity_check");
  IFL_TRY(st.Prepared("integrity check"));
  std::string out;
  int rc;
  while ((rc = st.Step()) == SQLITE_ROW) {
    if (!out.empty()) out += "\n";
    out += st.Text(0);
  }
  if (rc != SQLITE_DONE) return MakeError(ErrorCode::kIo, SqliteMessage(db_), path_.string());
  return out;
}

Result<std::optional<std::string>> ResultsStore::FindRecord(const EpisodeKey& key) {
  std::lock_guard lock(*mutex_);
  return StoredRecord(db_, key);
}

Status ResultsStore::Upsert(const StoredEpisode& row) {
  std::lock_guard lock(*mutex_);
  IFL_TRY(Exec("BEGIN IMMEDIATE"));
  if (auto st = WriteRow(db_, row.summary, row.record, row.finished_at, /*replace=*/true); !st) {
    (void)Exec("ROLLBACK");
    return st;
  }
  return Exec("COMMIT");
}

namespace {
Result<MergeReport> MergeRows(const std::filesystem::path& out,
                              const std::vector<std::filesystem::path>& inputs,
                              const std::vector<std::vector<StoredEpisode>>& all_rows,
                              const std::optional<Json>& configuration);
}  // namespace

Result<MergeReport> MergeStores(const std::filesystem::path& out,
                                const std::vector<std::filesystem::path>& inputs) {
  for (const auto& input : inputs) {
    if (!std::filesystem::exists(input)) {
      return MakeError(ErrorCode::kNotFound, "no such store", input.string());
    }
    std::error_code ec;
    if (std::filesystem::equivalent(out, input, ec)) {
      return MakeError(ErrorCode::kInvalidArgument, "an input is the output store", input.string());
    }
  }
  // Every input is read before the output is touched, so a bad input creates nothing; an
  // output this merge created is removed again when writing it fails.
  std::vector<std::vector<StoredEpisode>> all_rows;
  std::optional<Json> common;
  std::string common_from;
  auto agree = [&](const std::optional<Json>& c, const std::string& from) -> Status {
    if (!c) return {};
    if (!common) {
      common = c;
      common_from = from;
      return {};
    }
    if (const std::string diff =
            ConfigurationDifferences(*common, *c, true, "the first has", "the second");
        !diff.empty()) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("{} and {} hold episodes of different configurations ({}); "
                                   "merge only stores of one configuration",
                                   common_from, from, diff));
    }
    return {};
  };
  for (const auto& input : inputs) {
    IFL_ASSIGN_OR_RETURN(auto source, ResultsStore::Open(input, /*read_only=*/true));
    IFL_ASSIGN_OR_RETURN(auto rows, source.All());
    IFL_ASSIGN_OR_RETURN(auto configuration, source.Configuration());
    IFL_TRY(agree(configuration, input.string()));
    all_rows.push_back(std::move(rows));
  }
  std::error_code ec;
  const bool created = !std::filesystem::exists(out, ec);
  if (!created) {
    IFL_ASSIGN_OR_RETURN(auto existing, ResultsStore::Open(out, /*read_only=*/true));
    IFL_ASSIGN_OR_RETURN(auto configuration, existing.Configuration());
    IFL_TRY(agree(configuration, out.string()));
  }
  auto merged = MergeRows(out, inputs, all_rows, common);
  if (!merged && created) {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
      std::filesystem::remove(out.string() + suffix, ec);
    }
  }
  return merged;
}

namespace {

Result<MergeReport> MergeRows(const std::filesystem::path& out,
                              const std::vector<std::filesystem::path>& inputs,
                              const std::vector<std::vector<StoredEpisode>>& all_rows,
                              const std::optional<Json>& configuration) {
  IFL_ASSIGN_OR_RETURN(auto target, ResultsStore::Open(out));
  if (configuration) IFL_TRY(target.SetConfiguration(*configuration));
  MergeReport report;
  std::map<EpisodeKey, std::string> source_of;  // where the kept row came from
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const auto& input = inputs[k];
    for (const auto& row : all_rows[k]) {
      const EpisodeKey& key = row.summary.key;
      IFL_ASSIGN_OR_RETURN(auto stored, target.FindRecord(key));
      if (stored && *stored == row.record) {
        ++report.identical;
        continue;
      }
      if (stored) {
        auto [it, fresh] = source_of.try_emplace(key, out.string() + " (already there)");
        const bool replace = row.record < *stored;
        report.conflicts.push_back(fmt::format("{}: {} and {} hold different records; kept {}",
                                               key.ToString(), it->second, input.string(),
                                               replace ? input.string() : it->second));
        if (!replace) continue;
        it->second = input.string();
      } else {
        ++report.inserted;
        source_of[key] = input.string();
      }
      IFL_TRY(target.Upsert(row));
    }
  }
  return report;
}

}  // namespace

}  // namespace ifl::eval

namespace ifl::eval {

Result<StoreConfigMode> ParseStoreConfigMode(std::string_view text) {
  if (text == "match") return StoreConfigMode::kMatch;
  if (text == "new") return StoreConfigMode::kNew;
  if (text == "extend") return StoreConfigMode::kExtend;
  return MakeError(ErrorCode::kInvalidArgument,
                   fmt::format("--store-config must be match, new or extend, not '{}'", text));
}

std::string ConfigurationDifferences(const Json& stored, const Json& mine, bool missing_differs,
                                     std::string_view stored_label, std::string_view mine_label) {
  std::string out;
  auto add = [&](const std::string& key, const std::string& a, const std::string& b) {
    out += fmt::format("{}{}: {} {}, {} {}", out.empty() ? "" : "; ", key, stored_label, a,
                       mine_label, b);
  };
  for (const auto& [key, value] : mine.items()) {
    if (!stored.contains(key)) {
      if (missing_differs) add(key, "none", value.dump());
    } else if (stored[key] != value) {
      add(key, stored[key].dump(), value.dump());
    }
  }
  for (const auto& [key, value] : stored.items()) {
    if (!mine.contains(key)) add(key, value.dump(), "none");
  }
  return out;
}

Status AdoptConfiguration(ResultsStore& store, const Json& configuration, StoreConfigMode mode) {
  IFL_ASSIGN_OR_RETURN(std::optional<Json> stored, store.Configuration());
  IFL_ASSIGN_OR_RETURN(const long long episodes, store.Count());
  const std::string path = store.path().string();
  if (mode == StoreConfigMode::kNew) {
    if (episodes > 0) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("--store-config new: the store already holds {} episode{}; "
                                   "give a new --store",
                                   episodes, episodes == 1 ? "" : "s"),
                       path);
    }
    return store.SetConfiguration(configuration);
  }
  if (!stored) {
    if (episodes > 0 && mode != StoreConfigMode::kExtend) {
      return MakeError(
          ErrorCode::kInvalidArgument,
          fmt::format("the store holds {} episodes written before stores recorded their "
                      "configuration; if they are runs of this configuration, pass "
                      "--store-config extend to record it, else give another --store",
                      episodes),
          path);
    }
    return store.SetConfiguration(configuration);
  }
  const bool extend = mode == StoreConfigMode::kExtend;
  if (episodes == 0 && !extend) return store.SetConfiguration(configuration);
  if (const std::string diff = ConfigurationDifferences(*stored, configuration, !extend);
      !diff.empty()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("the store holds episodes of another configuration ({}); give "
                                 "another --store{}",
                                 diff,
                                 extend ? ""
                                        : " (or --store-config extend for options "
                                          "the store does not record yet)"),
                     path);
  }
  if (extend) {
    Json merged = *stored;
    for (const auto& [key, value] : configuration.items()) merged[key] = value;
    if (merged != *stored) return store.SetConfiguration(merged);
  }
  return {};
}

Json RecordConfiguration(const Json& record) {
  for (const char* key : {"bench", "run"}) {
    if (!record.is_object() || !record.contains(key) || !record[key].is_object()) continue;
    Json configuration = record[key];
    configuration.erase("sampler");
    configuration.erase("resumed_answers");
    return configuration;
  }
  return Json::object();
}

namespace {

// The options `a` and `b` both state, with their values in `a`.
Json CommonOptions(const Json& a, const Json& b) {
  Json out = Json::object();
  for (const auto& [key, value] : a.items()) {
    if (b.contains(key)) out[key] = value;
  }
  return out;
}

// The union of the records' configurations, each option from the first record stating it.
Json UnionOf(const std::vector<Json>& configurations) {
  Json out = Json::object();
  for (const Json& c : configurations) {
    for (const auto& [key, value] : c.items()) {
      if (!out.contains(key)) out[key] = value;
    }
  }
  return out;
}

}  // namespace

Status CheckRecordsConfiguration(const std::vector<Json>& configurations,
                                 const std::vector<std::string>& files) {
  IFL_CHECK(configurations.size() == files.size(), "one configuration per record file");
  // Each record against the union of those before it: the first to state an option sets it.
  Json seen = Json::object();
  std::map<std::string, std::size_t> stated_by;  // option -> the record that stated it first
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    const Json& mine = configurations[i];
    for (const auto& [key, value] : mine.items()) {
      if (!seen.contains(key)) {
        seen[key] = value;
        stated_by[key] = i;
      } else if (seen[key] != value) {
        const std::size_t first = stated_by[key];
        const std::string diff = ConfigurationDifferences(
            CommonOptions(configurations[first], mine), CommonOptions(mine, configurations[first]),
            true, "the first has", "the second");
        return MakeError(ErrorCode::kInvalidArgument,
                         fmt::format("{} and {} are episodes of different configurations ({}); "
                                     "import them into different stores",
                                     files[first], files[i], diff));
      }
    }
  }
  return {};
}

Status AdoptImportConfiguration(ResultsStore& store, const std::vector<Json>& configurations,
                                const std::vector<std::string>& files) {
  IFL_TRY(CheckRecordsConfiguration(configurations, files));
  IFL_ASSIGN_OR_RETURN(std::optional<Json> stored, store.Configuration());
  IFL_ASSIGN_OR_RETURN(const long long episodes, store.Count());
  const Json mine = UnionOf(configurations);
  if (episodes == 0) {
    if (mine.empty()) return {};
    return store.SetConfiguration(mine);
  }
  if (!stored) return {};  // a store written before configurations: nothing to check against
  for (std::size_t i = 0; i < configurations.size(); ++i) {
    const std::string diff = ConfigurationDifferences(CommonOptions(*stored, configurations[i]),
                                                      CommonOptions(configurations[i], *stored),
                                                      true, "the store has", "the record");
    if (!diff.empty()) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("{} is an episode of another configuration than the store "
                                   "holds ({}); import it into another store",
                                   files[i], diff),
                       store.path().string());
    }
  }
  return {};
}

}  // namespace ifl::eval
