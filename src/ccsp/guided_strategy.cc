#include "ccsp/guided_strategy.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <variant>

#include "ccsp/parameter_sampling.h"
#include "ccsp/rejection_strategy.h"
#include "constraints/parameter_bounds.h"
#include "constraints/plan_view.h"
#include "core/check.h"
#include "core/rng.h"

namespace ifl::ccsp {

namespace {

std::vector<std::string> ParameterNames(const program::ParameterDomain& domain) {
  std::vector<std::string> names;
  for (const program::ParameterSpec& s : domain) names.push_back(s.name);
  return names;
}

std::size_t IndexOf(const program::ParameterDomain& domain, const std::string& name) {
  for (std::size_t i = 0; i < domain.size(); ++i) {
    if (domain[i].name == name) return i;
  }
  return domain.size();
}

bool InBound(double v, const constraints::ParameterBound& b) {
  return (b.lower_open ? v > b.lo : v >= b.lo) && (b.upper_open ? v < b.hi : v <= b.hi);
}

std::map<std::string, double> NumericValues(const program::ParameterDomain& domain,
                                            const program::ParameterVector& values) {
  std::map<std::string, double> out;
  for (std::size_t i = 0; i < domain.size() && i < values.size(); ++i) {
    if (const double* v = std::get_if<double>(&values[i])) out[domain[i].name] = *v;
  }
  return out;
}

}  // namespace

Result<StrategyKind> ParseSampler(std::string_view name) {
  if (name == "rejection") return StrategyKind::kRejection;
  if (name == "guided") return StrategyKind::kGuided;
  if (name == "cem") return StrategyKind::kCem;
  return MakeError(ErrorCode::kInvalidArgument,
                   fmt::format("unknown sampler \"{}\" (rejection, guided, cem)", name));
}

std::string_view SamplerName(StrategyKind kind) {
  switch (kind) {
    case StrategyKind::kRejection:
      return "rejection";
    case StrategyKind::kGaussian:
      return "gaussian";
    case StrategyKind::kGuided:
      return "guided";
    case StrategyKind::kCem:
      return "cem";
  }
  return "?";
}

GuidedDomain NarrowDomain(const program::ParameterDomain& domain, const GuidanceOptions& options) {
  GuidedDomain g;
  g.domain = domain;
  const std::vector<std::string> names = ParameterNames(domain);
  GuidanceOptions guidance = options;
  const bool keep_fits = guidance.keep_names.empty() ? true : guidance.keep_names == names;
  std::erase_if(guidance.keep, [&](const program::ParameterVector& v) {
    return !keep_fits || v.size() != domain.size();
  });
  for (const constraints::Formula& f : guidance.constraints) {
    // Bounds come from the body's atoms when the formula has no quantifier prefix.
    std::vector<constraints::ParameterBound> bounds;
    if (f.quantifiers.empty()) bounds = constraints::ParameterBounds(f, names);
    std::vector<bool> used(f.body.atoms.size(), false);
    for (const constraints::ParameterBound& b : bounds) {
      const std::size_t i = IndexOf(g.domain, b.parameter);
      const std::string label = fmt::format("{} ({})", b.text, b.where);
      used[b.atom] = true;
      if (auto* c = std::get_if<program::ContinuousSampler>(&g.domain[i].sampler)) {
        double lo = std::max(c->min, b.lo), hi = std::min(c->max, b.hi);
        if (lo > hi) {
          g.ignored.push_back(fmt::format("{}: disjoint from gen_domain[{}] [{}, {}]", label,
                                          b.parameter, c->min, c->max));
          continue;
        }
        for (const program::ParameterVector& v : guidance.keep) {
          if (i < v.size()) {
            if (const double* x = std::get_if<double>(&v[i])) {
              lo = std::min(lo, *x);
              hi = std::max(hi, *x);
            }
          }
        }
        g.narrowed.push_back({b.parameter, c->min, c->max, lo, hi, label});
        c->min = lo;
        c->max = hi;
      } else if (auto* d = std::get_if<program::DiscreteSampler>(&g.domain[i].sampler)) {
        std::vector<ActionParam> kept;
        for (const ActionParam& v : d->values) {
          const double* x = std::get_if<double>(&v);
          bool keep = x == nullptr || InBound(*x, b);
          for (const program::ParameterVector& pv : guidance.keep)
            keep |= i < pv.size() && pv[i] == v;
          if (keep) kept.push_back(v);
        }
        if (kept.empty()) {
          g.ignored.push_back(
              fmt::format("{}: excludes every choice of gen_domain[{}]", label, b.parameter));
          continue;
        }
        g.narrowed.push_back({b.parameter, double(d->values.size()), double(d->values.size()),
                              double(kept.size()), double(kept.size()), label});
        d->values = std::move(kept);
      } else {
        g.ignored.push_back(fmt::format("{}: gen_domain[{}] is a grasp", label, b.parameter));
      }
    }
    constraints::Formula rest = f;
    rest.body.atoms.clear();
    for (std::size_t k = 0; k < f.body.atoms.size(); ++k) {
      if (!used[k]) rest.body.atoms.push_back(f.body.atoms[k]);
    }
    if (!rest.body.atoms.empty()) g.checks.push_back(std::move(rest));
  }
  return g;
}

Fitted FitValues(const program::ParameterDomain& domain,
                 const std::vector<program::ParameterVector>& values) {
  Fitted fit(domain.size());
  for (std::size_t i = 0; i < domain.size(); ++i) {
    if (const auto* c = std::get_if<program::ContinuousSampler>(&domain[i].sampler)) {
      std::vector<double> xs;
      for (const program::ParameterVector& v : values) {
        if (i < v.size()) {
          if (const double* x = std::get_if<double>(&v[i])) xs.push_back(*x);
        }
      }
      if (xs.empty()) continue;
      const double mean = std::accumulate(xs.begin(), xs.end(), 0.0) / double(xs.size());
      double var = 0.0;
      for (double x : xs) var += (x - mean) * (x - mean);
      const double floor = 0.02 * (c->max - c->min);
      fit[i].gaussian = {mean, std::max(std::sqrt(var / double(xs.size())), floor)};
    } else if (const auto* d = std::get_if<program::DiscreteSampler>(&domain[i].sampler)) {
      fit[i].weights.assign(d->values.size(), 1.0);  // add-one smoothing
      for (const program::ParameterVector& v : values) {
        for (std::size_t k = 0; k < d->values.size(); ++k) {
          if (i < v.size() && v[i] == d->values[k]) fit[i].weights[k] += 1.0;
        }
      }
    }
  }
  return fit;
}

Fitted FitElites(const program::ParameterDomain& domain, const std::vector<SampleOutcome>& outcomes,
                 double elite_fraction) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (outcomes[i].status != SampleStatus::kNotEvaluated) order.push_back(i);
  }
  auto score = [&](std::size_t i) {
    const SampleOutcome& o = outcomes[i];
    if (o.status == SampleStatus::kFeasible) return 1 << 20;
    return o.status == SampleStatus::kViolation ? o.failing_step : -1;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return score(a) > score(b); });
  const std::size_t n = std::max<std::size_t>(
      2, static_cast<std::size_t>(std::ceil(elite_fraction * double(order.size()))));
  order.resize(std::min(order.size(), n));
  std::vector<program::ParameterVector> elite;
  for (std::size_t i : order) elite.push_back(outcomes[i].values);
  return FitValues(domain, elite);
}

GuidedStrategy::GuidedStrategy(const program::ParameterDomain& domain,
                               const GuidanceOptions& guidance, std::optional<Fitted> fitted,
                               std::int64_t index_offset)
    : guided_(NarrowDomain(domain, guidance)),
      initial_(guidance.initial),
      roles_(guidance.roles),
      robot_(guidance.robot),
      max_redraws_(guidance.max_redraws),
      fitted_(std::move(fitted)),
      index_offset_(index_offset) {
  IFL_CHECK(!fitted_ || fitted_->size() == domain.size(), "a fit per domain entry");
  parameters_ = RejectionStrategy(domain).parameters();
  needs_grasp_source_ = NeedsGraspSource(domain);
}

program::ParameterVector GuidedStrategy::Draw(Rng& rng, std::uint64_t call_seed,
                                              sim::GraspSource* grasps,
                                              std::vector<GraspDrawFailure>& failures) const {
  DrawnParameters drawn = DrawParameters(guided_.domain, rng, grasps);
  failures = std::move(drawn.grasp_failures);
  if (!fitted_) return std::move(drawn.values);
  for (std::size_t i = 0; i < guided_.domain.size(); ++i) {
    const FittedParameter& fp = (*fitted_)[i];
    Rng g = Rng::Derive({call_seed, kCemStreamTag, static_cast<std::uint64_t>(i)});
    if (const auto* c = std::get_if<program::ContinuousSampler>(&guided_.domain[i].sampler)) {
      if (fp.gaussian) {
        drawn.values[i] =
            std::clamp(g.Normal(fp.gaussian->first, fp.gaussian->second), c->min, c->max);
      }
    } else if (const auto* d = std::get_if<program::DiscreteSampler>(&guided_.domain[i].sampler)) {
      if (fp.weights.size() == d->values.size() && !d->values.empty()) {
        const double total = std::accumulate(fp.weights.begin(), fp.weights.end(), 0.0);
        double u = g.Uniform() * total;
        std::size_t k = 0;
        while (k + 1 < fp.weights.size() && u >= fp.weights[k]) u -= fp.weights[k++];
        drawn.values[i] = d->values[k];
      }
    }
  }
  return std::move(drawn.values);
}

bool GuidedStrategy::Rejects(const program::ParameterVector& values, const Plan& plan) const {
  if (guided_.checks.empty()) return false;
  const constraints::PlanReading reading = constraints::ReadPlan(plan, initial_);
  constraints::EvaluationContext ctx;
  ctx.state = &reading.predicted;
  ctx.initial = &initial_;
  ctx.plan = &reading.plan;
  ctx.robot = robot_.get();
  ctx.parameters = NumericValues(guided_.domain, values);
  ctx.roles = roles_;
  ctx.quantify_unbound_roles = true;
  for (const constraints::Formula& f : guided_.checks) {
    if (constraints::Evaluate(f, ctx).truth == constraints::Truth::kFalse) return true;
  }
  return false;
}

std::vector<Proposal> GuidedStrategy::Propose(std::int64_t first, std::int64_t count,
                                              const SeedBase& seeds, program::Grounder* grounder,
                                              sim::GraspSource* grasps) const {
  IFL_CHECK(grounder != nullptr, "the guided strategy needs a grounder");
  IFL_CHECK(grasps != nullptr || !needs_grasp_source_,
            "GraspSampler(object) parameters need a grasp source");
  std::vector<program::ParameterVector> params;
  std::vector<std::vector<GraspDrawFailure>> failures(static_cast<std::size_t>(count));
  std::vector<std::uint64_t> call_seeds;
  for (std::int64_t k = 0; k < count; ++k) {
    const auto i = static_cast<std::uint64_t>(first + k + index_offset_);
    Rng rng = Rng::Derive({seeds.episode_seed, seeds.round, i});
    call_seeds.push_back(rng.NextU64());
    params.push_back(Draw(rng, call_seeds.back(), grasps, failures[static_cast<std::size_t>(k)]));
  }
  std::vector<Result<Plan>> plans =
      count == 1 ? std::vector<Result<Plan>>{grounder->Ground(params[0], call_seeds[0])}
                 : grounder->GroundBatch(params, call_seeds);
  IFL_CHECK(plans.size() == params.size(), "GroundBatch returned {} plans for {} inputs",
            plans.size(), params.size());
  std::vector<Proposal> out;
  out.reserve(params.size());
  for (std::size_t k = 0; k < params.size(); ++k) {
    const auto i = static_cast<std::uint64_t>(first + static_cast<std::int64_t>(k) + index_offset_);
    int redraws = 0;
    while (redraws < max_redraws_ && plans[k] && Rejects(params[k], *plans[k])) {
      ++redraws;
      Rng rng =
          Rng::Derive({seeds.episode_seed, seeds.round, i, static_cast<std::uint64_t>(redraws)});
      const std::uint64_t call_seed = rng.NextU64();
      params[k] = Draw(rng, call_seed, grasps, failures[k]);
      plans[k] = grounder->Ground(params[k], call_seed);
    }
    out.push_back(
        Proposal{std::move(params[k]), std::move(plans[k]), std::move(failures[k]), redraws});
  }
  return out;
}

}  // namespace ifl::ccsp
