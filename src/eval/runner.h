// Runs the pending episodes of a grid into a results store: finished keys are skipped
// (resume), the rest run on `jobs` worker threads, each finished episode is stored in its own
// transaction as soon as it returns, and a progress line reports ETA and success counts.
// The episode itself is a callback, so any method (or a test fake) plugs in.
#pragma once

#include <cstdio>
#include <functional>
#include <vector>

#include "core/concurrency_limit.h"
#include "core/error.h"
#include "core/json.h"
#include "eval/episode_key.h"
#include "eval/results_store.h"

namespace ifl::eval {

// What an episode gets besides its key: the shared limit on model requests in flight.
struct EpisodeEnv {
  ConcurrencyLimit* llm_limit = nullptr;
};

// Runs one episode and returns its record (docs/bench.md). An error means the episode could
// not be run (a crashed worker, an unreachable server): nothing is stored and a later run
// retries it. A task the method fails to solve is a record with success=false, not an error.
using RunEpisodeFn = std::function<Result<Json>(const EpisodeKey& key, const EpisodeEnv& env)>;

struct RunnerOptions {
  int jobs = 1;                  // worker threads (>= 1)
  int llm_concurrency = 0;       // model requests in flight across all workers; 0 = unlimited
  std::FILE* progress = stderr;  // null: no progress line
  // Stop scheduling new episodes after this many run errors (0 = never stop).
  int max_errors = 0;
  // Called (from the episode's worker thread) once an episode's record is committed to the
  // store: what the episode kept for a resume can go.
  std::function<void(const EpisodeKey&)> on_stored = nullptr;
};

struct EpisodeFailure {
  EpisodeKey key;
  Error error;
};

struct RunReport {
  int skipped = 0;                       // already in the store
  int stored = 0;                        // run now and stored
  int successes = 0;                     // of stored
  std::vector<EpisodeFailure> failures;  // not stored, in key order
  int conflicts = 0;  // stored concurrently by another process with a different record
};

// Runs every key of `keys` that is not in `store`. The record's task/method/seed and noise
// condition ("noise", docs/bench.md) must match the key (a mismatch is a failure); when the
// record omits them they are filled in ("noise" only for a noisy condition).
Result<RunReport> RunGrid(const std::vector<EpisodeKey>& keys, ResultsStore& store,
                          const RunEpisodeFn& run, const RunnerOptions& options);

}  // namespace ifl::eval
