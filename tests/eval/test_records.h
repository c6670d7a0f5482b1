// Helpers for the eval tests: a synthetic episode record for a key, and a temporary
// directory removed at the end of the test.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/json.h"
#include "eval/episode_key.h"

namespace ifl::eval::testing {

// A record whose success and metrics are a fixed function of the key, so any process can
// recompute what a stored row must hold.
inline Json SyntheticRecord(const EpisodeKey& key) {
  const bool success = (key.seed + static_cast<int>(key.task.size())) % 3 != 0;
  return Json{{"task", key.task},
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
