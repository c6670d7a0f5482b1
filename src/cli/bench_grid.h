// The benchmark grid named by `bench`'s options (--tasks, --methods, --seeds, --pose-noise,
// --feedback-noise): shared by the grid run (`bench`), which runs it, and `bench submit` /
// `bench status`, which split it into Slurm array tasks and count what each shard has stored.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "eval/grid.h"

namespace ifl::cli {

struct BenchGridSpec {
  std::string tasks = "paper";
  std::string methods;
  std::string seeds = "1-10";
  std::string pose_noise = "0";
  std::string feedback_noise = "none";
};

// --tasks: "all", a suite of the catalogue (paper, hard, blocks, drawing, ycb) or a list.
Result<std::vector<std::string>> SelectBenchTasks(std::string_view spec);

// The grid, or the first option's one-line error (tasks, methods, seeds, pose noise,
// feedback noise, in this order).
Result<eval::Grid> MakeBenchGrid(const BenchGridSpec& spec);

}  // namespace ifl::cli
