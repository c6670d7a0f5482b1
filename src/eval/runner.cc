#include "eval/runner.h"

#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "core/check.h"
#include "eval/progress_bar.h"

namespace ifl::eval {

namespace {

// Fills in or checks the key fields of `record`.
Status ReconcileKey(Json& record, const EpisodeKey& key) {
  if (!record.is_object()) {
    return MakeError(ErrorCode::kInvalidArgument, "the episode record is not a JSON object",
                     key.ToString());
  }
  auto check = [&](const char* field, const Json& expected) -> Status {
    auto it = record.find(field);
    if (it == record.end()) {
      record[field] = expected;
    } else if (*it != expected) {
      return MakeError(ErrorCode::kInvalidArgument,
                       fmt::format("record field '{}' is {} but the episode is {}", field,
                                   it->dump(), key.ToString()),
                       key.ToString());
    }
    return {};
  };
  IFL_TRY(check("task", key.task));
  IFL_TRY(check("method", key.method));
  IFL_TRY(check("seed", key.seed));
  // The noise condition: filled in when absent (a clean episode's record stays without it).
  auto noise = record.find("noise");
  if (noise == record.end() || noise->is_null()) {
    if (!key.noise.IsClean()) record["noise"] = key.noise.ToJson();
    return {};
  }
  IFL_ASSIGN_OR_RETURN(auto recorded, NoiseConditionFromJson(&*noise, key.ToString() + ": /noise"));
  if (recorded != key.noise) {
    return MakeError(ErrorCode::kInvalidArgument,
                     fmt::format("record field 'noise' is {} but the episode is {}",
                                 recorded.ToString(), key.ToString()),
                     key.ToString());
  }
  return {};
}

}  // namespace

Result<RunReport> RunGrid(const std::vector<EpisodeKey>& keys, ResultsStore& store,
                          const RunEpisodeFn& run, const RunnerOptions& options) {
  IFL_CHECK(options.jobs >= 1, "jobs must be at least 1, got {}", options.jobs);
  RunReport report;
  IFL_ASSIGN_OR_RETURN(auto done, store.DoneKeys());
  std::vector<EpisodeKey> pending;
  for (const auto& key : keys) {
    if (done.contains(key)) {
      ++report.skipped;
    } else {
      pending.push_back(key);
    }
  }

  ConcurrencyLimit llm_limit(options.llm_concurrency);
  const EpisodeEnv env{&llm_limit};
  ProgressBar progress(options.progress, static_cast<int>(pending.size()));
  std::atomic<std::size_t> next{0};
  std::atomic<int> errors{0};
  std::mutex report_mutex;
  std::optional<Error> store_error;  // a failing store stops everything

  auto worker = [&] {
    while (true) {
      if (options.max_errors > 0 && errors.load() >= options.max_errors) return;
      {
        std::lock_guard lock(report_mutex);
        if (store_error) return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= pending.size()) return;
      const EpisodeKey& key = pending[i];
      auto fail = [&](Error e) {
        errors.fetch_add(1);
        progress.Failed();
        std::lock_guard lock(report_mutex);
        report.failures.push_back({key, std::move(e)});
      };
      Result<Json> record = run(key, env);
      if (!record) {
        fail(record.error().WithContext(key.ToString()));
        continue;
      }
      if (auto st = ReconcileKey(*record, key); !st) {
        fail(st.error());
        continue;
      }
      auto summary = SummaryFromRecord(*record, key.ToString());
      if (!summary) {
        fail(summary.error());
        continue;
      }
      auto inserted = store.Insert(*summary, *record);
      if (!inserted) {
        std::lock_guard lock(report_mutex);
        if (!store_error) store_error = inserted.error();
        return;
      }
      if (options.on_stored) options.on_stored(key);
      progress.Finished(key.method, summary->success);
      std::lock_guard lock(report_mutex);
      ++report.stored;
      if (summary->success) ++report.successes;
      if (*inserted == InsertOutcome::kConflict) ++report.conflicts;
    }
  };

  const int threads = std::min<int>(options.jobs, std::max<int>(1, pending.size()));
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::jthread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  }
  progress.Close();
  if (store_error) return std::unexpected(*store_error);
  std::sort(report.failures.begin(), report.failures.end(),
            [](const EpisodeFailure& a, const EpisodeFailure& b) { return a.key < b.key; });
  return report;
}

}  // namespace ifl::eval
