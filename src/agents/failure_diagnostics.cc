#include "agents/failure_diagnostics.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <regex>
#include <set>

#include "agents/spatial_reasoning.h"

namespace ifl::agents {

std::string_view ToString(FailureKind kind) {
  switch (kind) {
    case FailureKind::kProgramError:
      return "program_error";
    case FailureKind::kInfeasible:
      return "infeasible";
    case FailureKind::kGoalNotMet:
      return "goal_not_met";
  }
  return "unknown";
}

namespace {

using sim::kBlockSize;

std::optional<Vec3> ActionPoint(const Action& a) {
  if (a.params.size() != 3) return std::nullopt;
  Vec3 p;
  for (int i = 0; i < 3; ++i) {
    const double* v = std::get_if<double>(&a.params[std::size_t(i)]);
    if (v == nullptr) return std::nullopt;
    p[i] = *v;
  }
  return p;
}

double XyDist(const Vec3& a, const Vec3& b) { return (a.head<2>() - b.head<2>()).norm(); }

std::string Fmt(const Vec3& p) {
  return fmt::format("[{:.3f}, {:.3f}, {:.3f}]", p.x(), p.y(), p.z());
}

// Object names mentioned in a violation ("object_5"), in order.
std::vector<std::string> MentionedObjects(const Violation& v) {
  std::vector<std::string> out;
  auto add = [&](const std::string& s) {
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  };
  for (const auto& e : v.entities) {
    if (e.rfind("object_", 0) == 0) add(e);
  }
  static const std::regex re(R"(object_\d+)");
  for (auto it = std::sregex_iterator(v.message.begin(), v.message.end(), re);
       it != std::sregex_iterator(); ++it) {
    add(it->str());
  }
  return out;
}

void DescribeNeighbourhood(const sim::Scene& scene, const Vec3& p, std::string& out) {
  const sim::SceneObject* target = nullptr;
  double best = 1e9;
  for (const auto& o : scene.objects) {
    const double d = (o.pose.position - p).norm();
    if (d < best) {
      best = d;
      target = &o;
    }
  }
  if (target != nullptr && best <= kBlockSize) {
    out += fmt::format("  the target point is {} m from the centre of {} ({} {})\n",
                       fmt::format("{:.3f}", best), target->name, target->color,
                       target->kind == sim::ObjectKind::kBlock ? "block" : "bowl");
    const SpatialRelations rel = ComputeSpatialRelations(scene);
    for (const auto& [base, chain] : rel.stacked_above) {
      if (base != target->name) continue;
      std::string list;
      for (const auto& c : chain) {
        const sim::SceneObject* o = scene.Find(c);
        list += fmt::format("{}{} (z {:.3f}, {:.3f} m above the target)", list.empty() ? "" : ", ",
                            c, o->pose.position.z(), o->pose.position.z() - p.z());
      }
      out += fmt::format("  objects stacked on {}: {}\n", target->name, list);
    }
  }
  std::string near;
  for (const auto& o : scene.objects) {
    if (&o == target) continue;
    const double d = XyDist(o.pose.position, p);
    if (d > kNearRadius) continue;
    near += fmt::format("{}{} ({:.3f} m away in xy, z {:.3f})", near.empty() ? "" : ", ", o.name, d,
                        o.pose.position.z());
  }
  out += fmt::format("  other objects within {:.2f} m (xy) of the target point: {}\n", kNearRadius,
                     near.empty() ? "none" : near);
}

void DescribeExample(const sim::Scene& scene, const FailureExample& ex, std::string& out) {
  if (ex.step < 0 || ex.step >= int(ex.plan.size())) return;
  const Action& a = ex.plan[std::size_t(ex.step)];
  out += fmt::format("Failing step {}: {}\n", ex.step, a.ToString());
  const std::optional<Vec3> p = ActionPoint(a);
  for (const Violation& v : ex.violations) {
    out += fmt::format("  violation ({}): {}\n", ToString(v.kind), v.message);
    if (v.kind == ViolationKind::kCollision && p) {
      for (const std::string& name : MentionedObjects(v)) {
        if (const sim::SceneObject* o = scene.Find(name)) {
          out += fmt::format(
              "  {} (initially at {}) is {:.3f} m from the target point in xy, "
              "{:+.3f} m in z\n",
              name, Fmt(o->pose.position), XyDist(o->pose.position, *p),
              o->pose.position.z() - p->z());
        }
      }
      if (auto it = v.values.find("penetration"); it != v.values.end()) {
        out += fmt::format("  penetration depth {:.4f} m\n", it->second);
      }
    } else if (v.kind == ViolationKind::kUnstablePlacement && p) {
      if (auto it = v.values.find("drift"); it != v.values.end()) {
        out +=
            fmt::format("  the placed object drifted {:.3f} m after release (threshold {:.3f})\n",
                        it->second, v.values.count("threshold") ? v.values.at("threshold") : 0.0);
      }
      out += fmt::format("  footprint overlap with the blocks below the place point: {:.0f}%\n",
                         100.0 * SupportOverlap(scene, *p));
    }
  }
  if (p) DescribeNeighbourhood(scene, *p, out);
}

std::string Range(const ccsp::ValueSummary& s) {
  if (s.count == 0) return "no samples";
  if (s.numeric) {
    return fmt::format("{} samples, min {:.3f}, q10 {:.3f}, median {:.3f}, q90 {:.3f}, max {:.3f}",
                       s.count, s.numeric->min, s.numeric->q10, s.numeric->q50, s.numeric->q90,
                       s.numeric->max);
  }
  std::string cats;
  for (const auto& [k, n] : s.categories)
    cats += fmt::format("{}{}: {}", cats.empty() ? "" : ", ", k, n);
  return fmt::format("{} samples ({})", s.count, cats);
}

}  // namespace

double SupportOverlap(const sim::Scene& scene, const Vec3& c) {
  // The placed block's centre is c; supports have their centre one block lower.
  double area = 0.0;
  for (const auto& o : scene.objects) {
    if (o.kind != sim::ObjectKind::kBlock) continue;
    if (std::abs(o.pose.position.z() + kBlockSize - c.z()) > 0.01) continue;
    const double ox = std::max(0.0, kBlockSize - std::abs(o.pose.position.x() - c.x()));
    const double oy = std::max(0.0, kBlockSize - std::abs(o.pose.position.y() - c.y()));
    area += ox * oy;
  }
  if (c.z() - kBlockSize / 2 < 0.01) return 1.0;  // on the table
  return std::min(1.0, area / (kBlockSize * kBlockSize));
}

std::string ComputeDiagnostics(const sim::Scene* scene, const FailureContext& context) {
  std::string out;
  if (scene != nullptr) {
    for (const FailureExample& ex : context.examples) DescribeExample(*scene, ex, out);
  }
  if (context.statistics != nullptr && !context.statistics->parameters.empty()) {
    const auto& st = *context.statistics;
    out += fmt::format(
        "Sampled parameters over {} samples ({} feasible, {} violating, {} program "
        "errors):\n",
        st.samples, st.feasible, st.violating, st.program_errors);
    for (const auto& p : st.parameters) {
      out += fmt::format("  {}: failing: {}; passing: {}\n", p.name, Range(p.failing),
                         Range(p.passing));
      // Per top failure mode: where in the range the samples showing it fell.
      for (const auto& [mode, summary] : p.by_mode) {
        out += fmt::format("    samples with \"{}\": {}\n", mode, Range(summary));
      }
    }
  }
  if (context.kind == FailureKind::kGoalNotMet) {
    out += fmt::format("Goal check: {}\n", context.goal_reason);
    if (context.final_state != nullptr && scene != nullptr) {
      for (const auto& o : scene->objects) {
        const sim::ObjectState* s = context.final_state->Find(o.name);
        if (s == nullptr) continue;
        if ((s->pose.position - o.pose.position).norm() < 0.005) continue;
        out += fmt::format("  {} moved from {} to {}\n", o.name, Fmt(o.pose.position),
                           Fmt(s->pose.position));
      }
    }
  }
  if (out.empty()) out = "none beyond the feedback above\n";
  return out;
}

}  // namespace ifl::agents
