#include "ccsp/parameter_sampling.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <variant>

#include "core/check.h"

namespace ifl::ccsp {

Pose DrawTopDownGrasp(Rng& rng) {
  const double x = rng.Uniform(-kGraspHalfExtent, kGraspHalfExtent);
  const double y = rng.Uniform(-kGraspHalfExtent, kGraspHalfExtent);
  const double yaw = rng.Uniform(-std::numbers::pi, std::numbers::pi);
  return Pose::FromXyzRpy(x, y, 0.0, 0.0, std::numbers::pi, yaw) *
         Pose::Translation(Vec3(0.0, 0.0, -kGraspLocalOffset));
}

program::ParameterVector DrawParameters(const program::ParameterDomain& domain, Rng& rng) {
  program::ParameterVector out;
  out.reserve(domain.size());
  for (const program::ParameterSpec& spec : domain) {
    if (const auto* c = std::get_if<program::ContinuousSampler>(&spec.sampler)) {
      out.emplace_back(c->min == c->max ? c->min : rng.Uniform(c->min, c->max));
    } else if (const auto* d = std::get_if<program::DiscreteSampler>(&spec.sampler)) {
      IFL_CHECK(!d->values.empty(), "DiscreteSampler '{}' is empty; ValidateDomain first",
                spec.name);
      out.push_back(d->values[rng.UniformInt(d->values.size())]);
    } else {
      out.emplace_back(DrawTopDownGrasp(rng));
    }
  }
  return out;
}

Status ValidateDomain(const program::ParameterDomain& domain) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < domain.size(); ++i) {
    const program::ParameterSpec& spec = domain[i];
    const std::string where = spec.name.empty() ? fmt::format("gen_domain[{}]", i)
                                                : fmt::format("gen_domain[{}]", spec.name);
    if (spec.name.empty()) {
      return MakeError(ErrorCode::kInvalidArgument, "a parameter has an empty name", where);
    }
    if (!names.insert(spec.name).second) {
      return MakeError(ErrorCode::kInvalidArgument, "duplicate parameter name", where);
    }
    if (const auto* c = std::get_if<program::ContinuousSampler>(&spec.sampler)) {
      if (!std::isfinite(c->min) || !std::isfinite(c->max)) {
        return MakeError(ErrorCode::kInvalidArgument, "ContinuousSampler bounds must be finite",
                         where);
      }
      if (c->min > c->max) {
        return MakeError(
            ErrorCode::kInvalidArgument,
            fmt::format("ContinuousSampler min {} is greater than max {}", c->min, c->max), where);
      }
    } else if (const auto* d = std::get_if<program::DiscreteSampler>(&spec.sampler)) {
      if (d->values.empty()) {
        return MakeError(ErrorCode::kInvalidArgument, "DiscreteSampler has no values", where);
      }
    }
  }
  return {};
}

}  // namespace ifl::ccsp
