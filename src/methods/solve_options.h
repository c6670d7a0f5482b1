// The CCSP options of a standalone solve (`instructflow solve`, Python's solve()): the budget,
// threads, seed and batch, and the sampler with the constraints that guide it (issue 18:
// `--sampler guided|cem --constraint F`). One place, so that the CLI and the Python API accept
// and refuse the same requests with the same words.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ccsp/ccsp_options.h"
#include "ccsp/task_problem.h"
#include "core/error.h"

namespace ifl::methods {

struct SolveRequest {
  std::int64_t budget = 0;  // 0: the task's paper budget
  int threads = 1;
  std::uint64_t seed = 0;  // the episode seed of sampling
  int top_k = 2;
  int batch = 0;  // 0: adaptive
  std::string sampler = "rejection";
  std::vector<std::string> constraints;  // formulas (docs/constraints.md), guided or cem only
  // How the options are named in errors (the CLI's "--sampler", "--constraint"); a constraint
  // is located as "<constraint_option>[i]:1:col".
  std::string sampler_option = "sampler";
  std::string constraint_option = "constraint";
};

// Errors, one line each: an unknown sampler, a constraint that does not parse (located), a
// constraint with the rejection sampler. on_progress is left to the caller.
Result<ccsp::CcspOptions> MakeSolveOptions(const ccsp::TaskProblem& problem,
                                           const SolveRequest& request);

}  // namespace ifl::methods
