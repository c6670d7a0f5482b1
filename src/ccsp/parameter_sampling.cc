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

DrawnParameters DrawParameters(const program::ParameterDomain& domain, Rng& rng,
                               sim::GraspSource* grasps) {
  DrawnParameters out;
  out.values.reserve(domain.size());
  for (std::size_t i = 0; i < domain.size(); ++i) {
    const program::ParameterSpec& spec = domain[i];
    if (const auto* c = std::get_if<program::ContinuousSampler>(&spec.sampler)) {
      out.values.emplace_back(c->min == c->max ? c->min : rng.Uniform(c->min, c->max));
    } else if (const auto* d = std::get_if<program::DiscreteSampler>(&spec.sampler)) {
      IFL_CHECK(!d->values.empty(), "DiscreteSampler '{}' is empty; ValidateDomain first",
                spec.name);
      out.values.push_back(d->values[rng.UniformInt(d->values.size())]);
    } else {
      const auto& g = std::get<program::GraspSampler>(spec.sampler);
      if (g.object.empty()) {
        out.values.emplace_back(DrawTopDownGrasp(rng));
        continue;
      }
      IFL_CHECK(grasps != nullptr, "GraspSampler('{}') needs a grasp source", g.object);
      Rng stream = Rng::Derive({rng.NextU64(), kGraspStreamTag});
      Result<Pose> grasp = grasps->SampleGrasp(g.object, stream);
      if (grasp) {
        out.values.emplace_back(*grasp);
        continue;
      }
      out.values.emplace_back(DrawTopDownGrasp(stream));
      out.grasp_failures.push_back(GraspDrawFailure{i, Violation{ViolationKind::kInfeasibleGrasp,
                                                                 "Infeasible grasp",
                                                                 {g.object, grasp.error().message},
                                                                 {}}});
    }
  }
  return out;
}

program::ParameterVector DrawParameters(const program::ParameterDomain& domain, Rng& rng) {
  return DrawParameters(domain, rng, nullptr).values;
}

bool NeedsGraspSource(const program::ParameterDomain& domain) {
  for (const program::ParameterSpec& spec : domain) {
    const auto* g = std::get_if<program::GraspSampler>(&spec.sampler);
    if (g != nullptr && !g->object.empty()) return true;
  }
  return false;
}

int PlanStepUsingPose(const Plan& plan, const Pose& pose) {
  constexpr double kTolerance = 1e-9;
  for (std::size_t s = 0; s < plan.size(); ++s) {
    for (const ActionParam& p : plan[s].params) {
      const Pose* q = std::get_if<Pose>(&p);
      if (q == nullptr) continue;
      if ((q->position - pose.position).norm() <= kTolerance &&
          q->orientation.angularDistance(pose.orientation) <= kTolerance) {
        return static_cast<int>(s);
      }
    }
  }
  return -1;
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
      if (!std::isfinite(c->max - c->min)) {
        return MakeError(
            ErrorCode::kInvalidArgument,
            fmt::format("ContinuousSampler({}, {}) is too wide to sample: its width is "
                        "not a finite number",
                        c->min, c->max),
            where);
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
