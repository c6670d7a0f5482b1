// The intervals a constraint states on gen_domain parameters: the atoms `p op c`, `c op p` and
// `p ∈ [lo, hi]` where p is a parameter (a bare symbol `offset_z`, or a call named like one,
// `place_z(?middle_block)`) and the bounds are numeric constants. The guided sampler narrows
// the sampled domain with them (ccsp/guided_strategy.h).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "constraints/evaluator.h"

namespace ifl::constraints {

struct ParameterBound {
  std::string parameter;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lower_open = false;
  bool upper_open = false;
  std::size_t atom = 0;  // index of the atom in the formula's body
  std::string where;     // "<source>:1:<column>" of the atom
  std::string text;      // the atom as printed
};

// One entry per bounding atom of `formula`'s body (negated atoms and '≠' bound nothing).
std::vector<ParameterBound> ParameterBounds(const Formula& formula,
                                            const std::vector<std::string>& parameters);

}  // namespace ifl::constraints
