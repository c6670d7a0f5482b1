// Slurm's client commands, as `bench submit` and `bench status` use them: `sbatch --parsable`
// to submit a script, `squeue` for the state of jobs the controller still knows. Slurm is
// found through PATH and SLURM_CONF like any Slurm command; no accounting database is
// needed (sacct is not used).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace ifl::cli::slurm {

// `sbatch --parsable ARGS... SCRIPT`: the job id ("12"; for an array, the array's job id).
// An sbatch that refuses the job is an error carrying its message.
Result<std::string> Submit(const std::vector<std::string>& args,
                           const std::filesystem::path& script);

struct QueuedJob {
  std::string job;    // the array's job id for an array task, else the job id
  int task = -1;      // the array task id, or -1 for a job that is not an array task
  std::string state;  // PENDING, RUNNING, COMPLETED, FAILED, TIMEOUT, CANCELLED, ...
};

// Every job the controller knows, finished ones included while it keeps them (MinJobAge),
// array tasks one per line (`squeue -h -r -t all`).
Result<std::vector<QueuedJob>> Queue();

// Waiting to run or running (PENDING, RUNNING, CONFIGURING, COMPLETING, SUSPENDED, ...): not
// ended.
bool IsActive(std::string_view state);
bool IsRunning(std::string_view state);

// "1-3,5,7-8" for sbatch --array.
std::string ArrayList(const std::vector<int>& tasks);

}  // namespace ifl::cli::slurm
