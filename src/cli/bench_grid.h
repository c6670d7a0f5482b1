// The benchmark grid named by `bench`'s options (--tasks, --methods, --seeds, --pose-noise,
// --feedback-noise, and --sampler, which is part of the InstructFlow methods' store key): shared by
// the grid run (`bench`), which runs it, and `bench submit` / `bench status`, which split it into
// Slurm array tasks and count what each shard has stored.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "eval/grid.h"
#include "methods/task_file.h"

namespace ifl::cli {

struct BenchGridSpec {
  std::string tasks = "paper";
  std::string methods;
  std::string seeds = "1-10";
  std::string pose_noise = "0";
  std::string feedback_noise = "none";
  std::string sampler = "rejection";  // --sampler of the InstructFlow methods
};

// --tasks: "all", a suite of the catalogue (paper, hard, blocks, drawing, ycb) or a comma list
// of catalog tasks and task files ("examples/tasks/*.toml": globbed here, since the shell does
// not expand a pattern inside a comma list). Task files are loaded into BenchTaskFiles().
Result<std::vector<std::string>> SelectBenchTasks(std::string_view spec);

// The own task files SelectBenchTasks loaded, by task name (methods/task_file.h).
std::map<std::string, methods::TaskFile>& BenchTaskFiles();

// The grid, or the first option's one-line error (tasks, methods, seeds, pose noise,
// feedback noise, sampler, in this order). With a non-default sampler, instructflow and
// instructflow-guided are named by their store key ("instructflow~sampler=guided",
// methods::MethodKey).
Result<eval::Grid> MakeBenchGrid(const BenchGridSpec& spec);

}  // namespace ifl::cli
