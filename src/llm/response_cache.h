// ResponseCache: a persistent SQLite store (WAL journal, safe across threads and processes)
// of model answers keyed by SHA-256 of provider + model + messages + options; and
// CachingProvider, the decorator that consults it. Only temperature-0 calls are cached,
// since only those are meant to be repeatable; ChatOptions::use_cache=false bypasses it.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "llm/provider.h"

struct sqlite3;

namespace ifl::llm {

// $INSTRUCTFLOW_LLM_CACHE, else $XDG_CACHE_HOME/instructflow/llm-cache.sqlite, else
// ~/.cache/instructflow/llm-cache.sqlite.
std::filesystem::path DefaultCachePath();

class ResponseCache {
 public:
  // Creates the file and its directory when missing.
  static Result<std::shared_ptr<ResponseCache>> Open(const std::filesystem::path& path);
  ~ResponseCache();
  ResponseCache(const ResponseCache&) = delete;
  ResponseCache& operator=(const ResponseCache&) = delete;

  // The key of a request sent to `provider` (its Describe()).
  static std::string Key(std::string_view provider, std::string_view model,
                         const std::vector<Message>& messages, const ChatOptions& options);

  Result<std::optional<ChatResponse>> Lookup(const std::string& key);
  Status Store(const std::string& key, std::string_view provider, const Json& request,
               const ChatResponse& response);
  Result<std::int64_t> Size();

  const std::filesystem::path& path() const { return path_; }

 private:
  ResponseCache(std::filesystem::path path, sqlite3* db) : path_(std::move(path)), db_(db) {}
  Error SqlError(std::string_view what) const;

  std::filesystem::path path_;
  sqlite3* db_;
  std::mutex mutex_;
};

class CachingProvider final : public Provider {
 public:
  CachingProvider(std::shared_ptr<Provider> inner, std::shared_ptr<ResponseCache> cache)
      : inner_(std::move(inner)), cache_(std::move(cache)) {}

  // A cache hit returns the stored answer with cached=true and the lookup's latency.
  // A cache that cannot be read is an error; one that cannot be written still returns the
  // answer and counts store_failures().
  Result<ChatResponse> Chat(const std::vector<Message>& messages,
                            const ChatOptions& options) override;
  std::string Model() const override { return inner_->Model(); }
  std::string Describe() const override { return inner_->Describe(); }

  std::int64_t hits() const { return hits_.load(); }
  std::int64_t misses() const { return misses_.load(); }
  std::int64_t store_failures() const { return store_failures_.load(); }

  static bool Cacheable(const ChatOptions& options) {
    return options.use_cache && options.temperature == 0.0;
  }

 private:
  std::shared_ptr<Provider> inner_;
  std::shared_ptr<ResponseCache> cache_;
  std::atomic<std::int64_t> hits_{0};
  std::atomic<std::int64_t> misses_{0};
  std::atomic<std::int64_t> store_failures_{0};
};

}  // namespace ifl::llm
