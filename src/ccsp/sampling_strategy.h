// The interface between the CCSP solver and the way candidate plans are produced: the
// rejection sampler over a program's domain (PRoC3S, protocol §1.5) or the Gaussian-noise
// resampler of a fixed plan (baselines, §1.9). The solver owns threads, seeds and counting.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ccsp/parameter_sampling.h"
#include "core/action.h"
#include "core/error.h"
#include "program/grounder.h"
#include "program/parameter_domain.h"

namespace ifl::ccsp {

// How a proposal's values are summarised in the statistics.
enum class ValueShape {
  kNumber,    // a double: numeric summary
  kCategory,  // a discrete choice (names or numbers): counts per value
  kPose,      // a Pose: numeric summaries of x, y, z and yaw
};

struct ParameterInfo {
  std::string name;
  ValueShape shape = ValueShape::kNumber;
};

// Identifies the random stream of sample `index`: Rng::Derive({episode_seed, round, index}).
struct SeedBase {
  std::uint64_t episode_seed = 0;
  std::uint64_t round = 0;
};

// One candidate: the values it was made from (one per ParameterInfo) and its plan, or the
// program error that prevented a plan (message = feedback text, e.g. a Python traceback).
struct Proposal {
  program::ParameterVector values;
  Result<Plan> plan;
  // GraspSampler(object) parameters without a grasp (their step is reported infeasible).
  std::vector<GraspDrawFailure> grasp_failures = {};
  // Draws the guided sampler's pre-physics check rejected before this one (never simulated).
  int redraws = 0;
};

class SamplingStrategy {
 public:
  virtual ~SamplingStrategy() = default;

  virtual std::string_view name() const = 0;
  virtual const std::vector<ParameterInfo>& parameters() const = 0;
  // Whether Propose needs a grounder (a worker of the program runtime).
  virtual bool needs_grounder() const = 0;
  // Whether Propose needs the worker simulator's grasp source (GraspSampler(object)).
  virtual bool needs_grasp_source() const { return false; }

  // Proposals for samples first .. first+count-1, element i for sample first+i. Each must be
  // a pure function of (seeds, sample index): never of the batch split or of earlier calls.
  // Thread-safe: several workers call it at once, each with its own grounder (or nullptr when
  // needs_grounder() is false) and its own simulator's grasp source (or nullptr).
  virtual std::vector<Proposal> Propose(std::int64_t first, std::int64_t count,
                                        const SeedBase& seeds, program::Grounder* grounder,
                                        sim::GraspSource* grasps) const = 0;
};

}  // namespace ifl::ccsp
