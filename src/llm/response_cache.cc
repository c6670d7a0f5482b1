#include "llm/response_cache.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <chrono>
#include <cstdlib>
#include <ctime>

#include "core/sha256.h"

namespace ifl::llm {
namespace {

// Finalizes a statement on every path out of a function.
struct Statement {
  sqlite3_stmt* stmt = nullptr;
  ~Statement() { sqlite3_finalize(stmt); }
};

}  // namespace

std::filesystem::path DefaultCachePath() {
  if (const char* path = std::getenv("INSTRUCTFLOW_LLM_CACHE"); path && *path) return path;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    return std::filesystem::path(xdg) / "instructflow" / "llm-cache.sqlite";
  }
  const char* home = std::getenv("HOME");
  return std::filesystem::path(home && *home ? home : ".") / ".cache" / "instructflow" /
         "llm-cache.sqlite";
}

Result<std::shared_ptr<ResponseCache>> ResponseCache::Open(const std::filesystem::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  sqlite3* db = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &db,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    std::string message = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close(db);
    return MakeError(ErrorCode::kIo, "cannot open the LLM cache: " + message, path.string());
  }
  std::shared_ptr<ResponseCache> cache(new ResponseCache(path, db));
  sqlite3_busy_timeout(db, 10000);  // other processes (parallel runs) may hold the lock
  const char* schema =
      "PRAGMA journal_mode=WAL;"
      "PRAGMA synchronous=NORMAL;"
      "CREATE TABLE IF NOT EXISTS responses ("
      "  key TEXT PRIMARY KEY,"
      "  provider TEXT NOT NULL,"
      "  request TEXT NOT NULL,"
      "  response TEXT NOT NULL,"
      "  created_unix INTEGER NOT NULL);";
  char* error = nullptr;
  if (sqlite3_exec(db, schema, nullptr, nullptr, &error) != SQLITE_OK) {
    std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    return MakeError(ErrorCode::kIo, "cannot initialise the LLM cache: " + message, path.string());
  }
  return cache;
}

ResponseCache::~ResponseCache() { sqlite3_close(db_); }

Error ResponseCache::SqlError(std::string_view what) const {
  return Error{ErrorCode::kIo, fmt::format("LLM cache {}: {}", what, sqlite3_errmsg(db_)),
               path_.string()};
}

std::string ResponseCache::Key(std::string_view provider, std::string_view model,
                               const std::vector<Message>& messages, const ChatOptions& options) {
  return Sha256Hex(std::string(provider) + "\n" + RequestToJson(model, messages, options).dump());
}

Result<std::optional<ChatResponse>> ResponseCache::Lookup(const std::string& key) {
  std::lock_guard lock(mutex_);
  Statement s;
  if (sqlite3_prepare_v2(db_, "SELECT response FROM responses WHERE key = ?1", -1, &s.stmt,
                         nullptr) != SQLITE_OK) {
    return std::unexpected(SqlError("lookup"));
  }
  sqlite3_bind_text(s.stmt, 1, key.data(), static_cast<int>(key.size()), SQLITE_TRANSIENT);
  const int rc = sqlite3_step(s.stmt);
  if (rc == SQLITE_DONE) return std::optional<ChatResponse>();
  if (rc != SQLITE_ROW) return std::unexpected(SqlError("lookup"));
  const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(s.stmt, 0));
  const std::string where = "cache entry " + key.substr(0, 12);
  IFL_ASSIGN_OR_RETURN(auto json, ParseJson(text ? text : "", where));
  IFL_ASSIGN_OR_RETURN(auto response, ResponseFromJson(json, where));
  return std::optional<ChatResponse>(std::move(response));
}

Status ResponseCache::Store(const std::string& key, std::string_view provider, const Json& request,
                            const ChatResponse& response) {
  const std::string request_text = request.dump();
  const std::string response_text = ResponseToJson(response).dump();
  std::lock_guard lock(mutex_);
  Statement s;
  if (sqlite3_prepare_v2(db_,
                         "INSERT OR REPLACE INTO responses (key, provider, request, response, "
                         "created_unix) VALUES (?1, ?2, ?3, ?4, ?5)",
                         -1, &s.stmt, nullptr) != SQLITE_OK) {
    return std::unexpected(SqlError("store"));
  }
  sqlite3_bind_text(s.stmt, 1, key.data(), static_cast<int>(key.size()), SQLITE_TRANSIENT);
  sqlite3_bind_text(s.stmt, 2, provider.data(), static_cast<int>(provider.size()),
                    SQLITE_TRANSIENT);
  sqlite3_bind_text(s.stmt, 3, request_text.data(), static_cast<int>(request_text.size()),
                    SQLITE_TRANSIENT);
  sqlite3_bind_text(s.stmt, 4, response_text.data(), static_cast<int>(response_text.size()),
                    SQLITE_TRANSIENT);
  sqlite3_bind_int64(s.stmt, 5, static_cast<sqlite3_int64>(std::time(nullptr)));
  if (sqlite3_step(s.stmt) != SQLITE_DONE) return std::unexpected(SqlError("store"));
  return {};
}

Result<std::int64_t> ResponseCache::Size() {
  std::lock_guard lock(mutex_);
  Statement s;
  if (sqlite3_prepare_v2(db_, "SELECT COUNT(*) FROM responses", -1, &s.stmt, nullptr) !=
          SQLITE_OK ||
      sqlite3_step(s.stmt) != SQLITE_ROW) {
    return std::unexpected(SqlError("count"));
  }
  return sqlite3_column_int64(s.stmt, 0);
}

Result<ChatResponse> CachingProvider::Chat(const std::vector<Message>& messages,
                                           const ChatOptions& options) {
  if (!Cacheable(options)) return inner_->Chat(messages, options);
  const auto start = std::chrono::steady_clock::now();
  const std::string provider = inner_->Describe();
  const std::string key = ResponseCache::Key(provider, inner_->Model(), messages, options);
  IFL_ASSIGN_OR_RETURN(auto hit, cache_->Lookup(key));
  if (hit) {
    ++hits_;
    hit->cached = true;
    hit->attempts = 0;
    hit->latency_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return *hit;
  }
  ++misses_;
  IFL_ASSIGN_OR_RETURN(auto response, inner_->Chat(messages, options));
  // The answer is returned even when it cannot be stored: losing it would cost a model call.
  if (!cache_->Store(key, provider, RequestToJson(inner_->Model(), messages, options), response)) {
    ++store_failures_;
  }
  return response;
}

}  // namespace ifl::llm
