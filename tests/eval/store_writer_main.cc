// Child process of the kill test: runs a fake grid (tasks t0..t{T-1} × methods m0, m1 ×
// seeds 1..S) into the store, each episode taking a few milliseconds, until done or killed.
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
  Grid grid;
  for (int t = 0; t < std::atoi(argv[2]); ++t) grid.tasks.push_back(fmt::format("t{}", t));
  grid.methods = {"m0", "m1"};
  for (int s = 1; s <= std::atoi(argv[3]); ++s) grid.seeds.push_back(s);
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
