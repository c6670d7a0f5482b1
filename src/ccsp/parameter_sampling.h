// Drawing a parameter vector from a program's ParameterDomain with the host's Rng, the
// protocol's top-down grasp sampler, grasps from a simulator's grasp source, and the domain
// check done before any sampling. Python's `random` is never used: every draw is a function
// of the Rng passed in.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/pose.h"
#include "core/rng.h"
#include "core/violation.h"
#include "program/parameter_domain.h"
#include "sim/simulator.h"

namespace ifl::ccsp {

// Protocol §1.4 GraspSampler: x, y ~ U(-0.04, 0.04), yaw ~ U(-pi, pi), roll 0, pitch pi, then
// a local (0, 0, -0.005) offset, which the pitch flip turns into z = +0.005 in the object
// frame. Draw order: x, y, yaw.
inline constexpr double kGraspHalfExtent = 0.04;
inline constexpr double kGraspLocalOffset = 0.005;
Pose DrawTopDownGrasp(Rng& rng);

// Tag of the grasp sub-stream: Rng::Derive({rng.NextU64(), kGraspStreamTag}).
inline constexpr std::uint64_t kGraspStreamTag = 0x6772617370;  // "grasp"

// A GraspSampler(object) parameter whose grasp source found no grasp. Its value is then the
// protocol's blind draw, and the sample is reported as `violation` ("Infeasible grasp") at
// the first plan step that uses that value (see PlanStepUsingPose).
struct GraspDrawFailure {
  std::size_t parameter = 0;  // index in the domain
  Violation violation;
};

struct DrawnParameters {
  program::ParameterVector values;
  std::vector<GraspDrawFailure> grasp_failures;
};

// One value per spec, in the domain's order: ContinuousSampler -> U[min, max) (min when
// min == max), DiscreteSampler -> uniform choice, bare GraspSampler() -> DrawTopDownGrasp(rng).
// GraspSampler(object) -> grasps->SampleGrasp(object, g) with g = Rng::Derive({rng.NextU64(),
// kGraspStreamTag}): it takes exactly one number from `rng` however many tries the grasp
// source needs, so the other parameters' values do not depend on it. `grasps` must not be
// null when the domain has a GraspSampler(object) (CheckGraspSource).
DrawnParameters DrawParameters(const program::ParameterDomain& domain, Rng& rng,
                               sim::GraspSource* grasps);
// The values alone, for domains without GraspSampler(object).
program::ParameterVector DrawParameters(const program::ParameterDomain& domain, Rng& rng);

// Whether some parameter is a GraspSampler(object).
bool NeedsGraspSource(const program::ParameterDomain& domain);

// The first step of `plan` with a pose parameter equal to `pose` (within 1e-9 m and 1e-9 rad:
// values come back from Python through Euler angles); -1 when no step uses it.
int PlanStepUsingPose(const Plan& plan, const Pose& pose);

// Rejects what DrawParameters cannot sample: an empty DiscreteSampler, min > max or a
// non-finite bound, a duplicate or empty name. `where` is "gen_domain[<name>]".
Status ValidateDomain(const program::ParameterDomain& domain);

}  // namespace ifl::ccsp
