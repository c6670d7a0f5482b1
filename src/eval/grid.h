// The benchmark grid: tasks × methods × noise conditions × seeds, parsed from the `bench`
// options (--tasks all|paper|hard|LIST, --methods LIST, --seeds 1-10 or 1,3,5, --pose-noise
// 0,0.01, --feedback-noise incorrect), and the deterministic `--shard i/N` partition that
// lets N machines split a grid and covers it exactly once.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "eval/episode_key.h"

namespace ifl::eval {

// A task the grid may name: its registry name and suite ("paper" or "hard").
struct TaskInfo {
  std::string name;
  std::string suite;
};

// The paper's ten tasks in the order of its tables (Star, Arrow, Letters, Enclosed, Pyramid,
// Line, Packing, Unstack, YCB-Packing, YCB-Stacking), used when no task registry is given.
const std::vector<TaskInfo>& PaperTasks();

// The protocol's seeds: 1..10.
std::vector<int> PaperSeeds();

// "all" (every task of `catalogue`), a suite name ("paper", "hard"), or a comma list of task
// names; an unknown name is an error listing the valid ones. Order: catalogue order for a
// suite, the given order for a list; duplicates are an error.
Result<std::vector<std::string>> SelectTasks(std::string_view spec,
                                             const std::vector<TaskInfo>& catalogue);
// A non-empty comma list of distinct, non-empty names.
Result<std::vector<std::string>> ParseNameList(std::string_view spec, std::string_view what);
// "1-10", "1,3,5", "1-3,7": distinct non-negative integers, in the given order.
Result<std::vector<int>> ParseSeeds(std::string_view spec);

struct Shard {
  int index = 1;  // 1-based: 1..count
  int count = 1;
  // True when `key` belongs to this shard: MixSeed(StableHash) mod count == index - 1. The
  // assignment of an episode depends only on its key, never on the rest of the grid, so
  // stores of different grid runs can still be merged shard by shard.
  bool Contains(const EpisodeKey& key) const;
};

// "0.01" or "0,0.005,0.01,0.02": distinct finite sigmas >= 0 (metres), in the given order.
Result<std::vector<double>> ParsePoseNoise(std::string_view spec);
// "incorrect", "none,incorrect,incomplete": distinct feedback-noise kinds.
Result<std::vector<FeedbackNoise>> ParseFeedbackNoiseList(std::string_view spec);
// Every (sigma, kind) pair, sigma-major: one condition per pair.
std::vector<NoiseCondition> NoiseConditions(const std::vector<double>& sigmas,
                                            const std::vector<FeedbackNoise>& kinds);

// "i/N" with 1 <= i <= N.
Result<Shard> ParseShard(std::string_view spec);

struct Grid {
  std::vector<std::string> tasks;
  std::vector<std::string> methods;
  std::vector<int> seeds;
  std::vector<NoiseCondition> conditions = {NoiseCondition{}};  // the clean condition

  // Every key, task-major, then method, then condition, then seed (the order episodes are
  // scheduled in).
  std::vector<EpisodeKey> Keys() const;
  std::vector<EpisodeKey> Keys(const Shard& shard) const;
  std::size_t size() const {
    return tasks.size() * methods.size() * conditions.size() * seeds.size();
  }
};

}  // namespace ifl::eval
