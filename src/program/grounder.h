// What plan checking needs from a loaded program: turn parameter vectors into grounded plans.
// The sandboxed Python runtime implements it; tests may implement it in C++.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/action.h"
#include "core/error.h"
#include "program/parameter_domain.h"

namespace ifl::program {

// What grounding costs, as measured so far: the fixed cost of one round trip (a GroundBatch
// of any size) and the cost of each call in it, in seconds.
struct GroundingCost {
  double round_trip_seconds = 0.0;
  double per_call_seconds = 0.0;
};

class Grounder {
 public:
  virtual ~Grounder() = default;

  // The parameters of the loaded program.
  virtual const ParameterDomain& domain() const = 0;

  // gen_plan(initial, *params). `call_seed` seeds any `.sample()` the program calls inside
  // gen_plan, so the result is a pure function of (params, call_seed). A program error (an
  // exception, a timeout, a bad return type) is an Error whose message is the feedback text.
  virtual Result<Plan> Ground(const ParameterVector& params, std::uint64_t call_seed) = 0;

  // Many calls in one round trip; element i corresponds to params[i] and seeds[i].
  virtual std::vector<Result<Plan>> GroundBatch(const std::vector<ParameterVector>& params,
                                                const std::vector<std::uint64_t>& seeds) {
    std::vector<Result<Plan>> out;
    out.reserve(params.size());
    for (std::size_t i = 0; i < params.size(); ++i) out.push_back(Ground(params[i], seeds[i]));
    return out;
  }

  // The measured cost, for choosing batch sizes (ccsp's adaptive batching); nullopt when
  // unknown or when a batch costs no more than its calls (an in-process grounder).
  virtual std::optional<GroundingCost> cost() const { return std::nullopt; }
};

}  // namespace ifl::program
