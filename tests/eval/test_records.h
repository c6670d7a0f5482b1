// Helpers for the eval tests: a synthetic episode record for a key, the kill test's grid,
// and a temporary directory removed at the end of the test.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/json.h"
#include "eval/episode_key.h"
#include "eval/grid.h"

namespace ifl::eval::testing {

// A record whose success and metrics are a fixed function of the key, so any process can
// recompute what a stored row must hold.
// A noisy key's record carries its "noise" object (as the runner would fill it in) and
// its success also depends on the condition.
inline Json SyntheticRecord(const EpisodeKey& key) {
  const int noise =
      static_cast<int>(key.noise.pose_sigma * 1000) + static_cast<int>(key.noise.feedback);
  const bool success = (key.seed + static_cast<int>(key.task.size()) + noise) % 3 != 0;
  Json record{{"task", key.task},
              {"method", key.method},
              {"seed", key.seed},
              {"success", success},
              {"metrics",
               {{"feedback_rounds", key.seed % 4},
                {"wall_seconds", 10.0 + key.seed},
                {"model_seconds", 4.0 + 0.5 * key.seed},
                {"model_calls", 1 + key.seed % 4},
                {"prompt_tokens", 1000 * key.seed},
                {"completion_tokens", 100 * key.seed},
                {"ccsp_samples", 50 * key.seed},
                {"ccsp_seconds", 0.25 * key.seed}}}};
  if (!key.noise.IsClean()) record["noise"] = key.noise.ToJson();
  return record;
}

// The grid of the kill test (its writer process and the test itself): tasks t0..t{T-1} ×
// methods m0, m1 × {clean, pose 0.01, incorrect feedback} × seeds 1..S.
inline Grid WriterGrid(int tasks, int seeds) {
  Grid grid;
  for (int t = 0; t < tasks; ++t) grid.tasks.push_back("t" + std::to_string(t));
  grid.methods = {"m0", "m1"};
  grid.conditions = {NoiseCondition{}, NoiseCondition{0.01, FeedbackNoise::kNone},
                     NoiseCondition{0.0, FeedbackNoise::kIncorrect}};
  for (int s = 1; s <= seeds; ++s) grid.seeds.push_back(s);
  return grid;
}

class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "ifl_eval_test_XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace ifl::eval::testing
