// Child process of the kill test: runs a fake grid (testing::WriterGrid: tasks × methods ×
// noise conditions × seeds) into the store, each episode taking a few milliseconds, until
// done or killed.
// Usage: eval_store_writer STORE TASKS SEEDS JOBS
#include <fmt/core.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "eval/grid.h"
#include "eval/runner.h"
#include "test_records.h"

int main(int argc, char** argv) {
  using namespace ifl::eval;
  if (argc != 5) {
    fmt::print(stderr, "usage: eval_store_writer STORE TASKS SEEDS JOBS\n");
    return 2;
  }
  const Grid grid = testing::WriterGrid(std::atoi(argv[2]), std::atoi(argv[3]));
  auto store = ResultsStore::Open(argv[1]);
  if (!store) {
    fmt::print(stderr, "{}\n", store.error().ToString());
    return 1;
  }
  auto run = [](const EpisodeKey& key, const EpisodeEnv&) -> ifl::Result<ifl::Json> {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    return testing::SyntheticRecord(key);
  };
  auto report = RunGrid(grid.Keys(), *store, run,
                        RunnerOptions{.jobs = std::atoi(argv[4]), .progress = nullptr});
  if (!report) {
    fmt::print(stderr, "{}\n", report.error().ToString());
    return 1;
  }
  return 0;
}
