// The typed description of a plan program's free parameters, as `gen_domain(initial)` returns
// it: one entry per parameter of `gen_plan` after `initial`, in `gen_plan`'s order. Sampling
// happens in C++ with the host's Rng (ccsp/), never with Python's `random`.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "core/action.h"

namespace ifl::program {

// ContinuousSampler(min, max): uniform in [min, max).
struct ContinuousSampler {
  double min = 0.0;
  double max = 1.0;
  bool operator==(const ContinuousSampler&) const = default;
};

// DiscreteSampler(values): uniform choice; values are numbers or strings.
struct DiscreteSampler {
  std::vector<ActionParam> values;
  bool operator==(const DiscreteSampler&) const = default;
};

// GraspSampler(object) of the YCB domain: a top-down grasp (RavenGrasp, object frame) of
// `object` that holds it, drawn by the simulator's grasp source (sim::GraspSource,
// domains/ycb/grasp_sampler.h). A bare GraspSampler() (`object` empty) is the protocol's blind
// draw (§1.4: x, y ~ U(-0.04, 0.04) about the centroid, not checked to hold anything).
struct GraspSampler {
  std::string object;
  bool operator==(const GraspSampler&) const = default;
};

using Sampler = std::variant<ContinuousSampler, DiscreteSampler, GraspSampler>;

struct ParameterSpec {
  std::string name;
  Sampler sampler;
  bool operator==(const ParameterSpec&) const = default;
};

using ParameterDomain = std::vector<ParameterSpec>;

// One value per ParameterSpec, same order.
using ParameterVector = std::vector<ActionParam>;

}  // namespace ifl::program
