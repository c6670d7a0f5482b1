// Drawing a parameter vector from a program's ParameterDomain with the host's Rng, the
// protocol's top-down grasp sampler, and the domain check done before any sampling.
// Python's `random` is never used: every draw is a function of the Rng passed in.
#pragma once

#include "core/error.h"
#include "core/pose.h"
#include "core/rng.h"
#include "program/parameter_domain.h"

namespace ifl::ccsp {

// Protocol §1.4 GraspSampler: x, y ~ U(-0.04, 0.04), yaw ~ U(-pi, pi), roll 0, pitch pi, then
// a local (0, 0, -0.005) offset, which the pitch flip turns into z = +0.005 in the object
// frame. Draw order: x, y, yaw.
inline constexpr double kGraspHalfExtent = 0.04;
inline constexpr double kGraspLocalOffset = 0.005;
Pose DrawTopDownGrasp(Rng& rng);

// One value per spec, in the domain's order: ContinuousSampler -> U[min, max) (min when
// min == max), DiscreteSampler -> uniform choice, GraspSampler -> DrawTopDownGrasp.
program::ParameterVector DrawParameters(const program::ParameterDomain& domain, Rng& rng);

// Rejects what DrawParameters cannot sample: an empty DiscreteSampler, min > max or a
// non-finite bound, a duplicate or empty name. `where` is "gen_domain[<name>]".
Status ValidateDomain(const program::ParameterDomain& domain);

}  // namespace ifl::ccsp
