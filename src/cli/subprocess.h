// Runs a program (found on PATH) to completion and captures its output: the Slurm client
// commands (sbatch, squeue) of `bench submit` and `bench status`.
#pragma once

#include <string>
#include <vector>

#include "core/error.h"

namespace ifl::cli {

struct ProgramOutput {
  int exit_code = -1;  // -1 when a signal ended it
  std::string out;
  std::string err;
};

// argv[0] is looked up on PATH; the child inherits the environment, reads /dev/null.
// kNotFound when argv[0] is not on PATH, kIo when it cannot be started.
Result<ProgramOutput> RunProgram(const std::vector<std::string>& argv);

}  // namespace ifl::cli
