#include "agents/spatial_reasoning.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace ifl::agents {

namespace {

using sim::kBlockSize;
using sim::ObjectKind;
using sim::SceneObject;

double XyDistance(const SceneObject& a, const SceneObject& b) {
  return (a.pose.position.head<2>() - b.pose.position.head<2>()).norm();
}

bool FootprintsOverlap(const SceneObject& a, const SceneObject& b) {
  const Vec3 d = a.pose.position - b.pose.position;
  return std::abs(d.x()) < kBlockSize && std::abs(d.y()) < kBlockSize;
}

// a rests directly on b.
bool IsOn(const SceneObject& a, const SceneObject& b, const RelationOptions& o) {
  if (a.kind != ObjectKind::kBlock || b.kind != ObjectKind::kBlock) return false;
  const double dz = a.pose.position.z() - b.pose.position.z();
  return FootprintsOverlap(a, b) && std::abs(dz - kBlockSize) <= o.stack_z_tolerance;
}

bool IsInside(const SceneObject& a, const SceneObject& bowl, const RelationOptions& o) {
  if (a.kind != ObjectKind::kBlock || bowl.kind != ObjectKind::kBowl) return false;
  const double dz = a.pose.position.z() - bowl.pose.position.z();
  return XyDistance(a, bowl) <= o.bowl_radius && dz <= o.bowl_max_dz;
}

// Free xy space between two axis-aligned block footprints on one level (Chebyshev), or a
// negative number when they overlap.
double FootprintGap(const SceneObject& a, const SceneObject& b) {
  const Vec3 d = a.pose.position - b.pose.position;
  return std::max(std::abs(d.x()), std::abs(d.y())) - kBlockSize;
}

double Round4(double x) { return std::round(x * 1e4) / 1e4; }

}  // namespace

SpatialRelations ComputeSpatialRelations(const sim::Scene& scene, const RelationOptions& o) {
  SpatialRelations out;
  const auto& objs = scene.objects;
  const std::size_t n = objs.size();
  std::vector<std::vector<std::size_t>> on_top(n);  // on_top[b] = objects directly on b
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const double dist = (objs[i].pose.position - objs[j].pose.position).norm();
      if (IsOn(objs[i], objs[j], o)) {
        out.relations.push_back({objs[i].name, objs[j].name, "on", dist, 0.0});
        out.relations.push_back({objs[j].name, objs[i].name, "under", dist, 0.0});
        on_top[j].push_back(i);
      } else if (IsInside(objs[i], objs[j], o)) {
        out.relations.push_back({objs[i].name, objs[j].name, "inside", dist, 0.0});
      } else if (i < j && objs[i].kind == ObjectKind::kBlock &&
                 objs[j].kind == ObjectKind::kBlock &&
                 std::abs(objs[i].pose.position.z() - objs[j].pose.position.z()) <=
                     o.level_z_tolerance) {
        const double gap = FootprintGap(objs[i], objs[j]);
        if (gap <= o.adjacent_gap) {
          out.relations.push_back(
              {objs[i].name, objs[j].name, "adjacent", dist, std::max(0.0, gap)});
        }
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (objs[i].kind != ObjectKind::kBlock) continue;
    if (on_top[i].empty()) {
      out.clear.push_back(objs[i].name);
      continue;
    }
    std::vector<std::string> chain;
    std::vector<bool> seen(n, false);
    std::function<void(std::size_t)> walk = [&](std::size_t b) {
      for (std::size_t a : on_top[b]) {
        if (seen[a]) continue;
        seen[a] = true;
        chain.push_back(objs[a].name);
        walk(a);
      }
    };
    walk(i);
    out.stacked_above.emplace_back(objs[i].name, std::move(chain));
  }
  return out;
}

std::vector<ObjectDensity> ComputeObjectDensity(const sim::Scene& scene, const RelationOptions& o) {
  std::vector<ObjectDensity> out;
  const auto& objs = scene.objects;
  for (std::size_t i = 0; i < objs.size(); ++i) {
    ObjectDensity d;
    d.object = objs[i].name;
    double load = 0.0;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < objs.size(); ++j) {
      if (i == j) continue;
      const double dist = XyDistance(objs[i], objs[j]);
      if (dist < nearest) {
        nearest = dist;
        d.nearest = objs[j].name;
      }
      if (dist >= o.density_radius) continue;
      ++d.neighbours;
      // Touching (centres one block apart) or closer counts 1, fading to 0 at the radius.
      const double w = 1.0 - (dist - kBlockSize) / (o.density_radius - kBlockSize);
      load += std::clamp(w, 0.0, 1.0);
    }
    d.density = std::min(1.0, load / double(o.density_saturation));
    d.nearest_distance = std::isfinite(nearest) ? nearest : 0.0;
    out.push_back(std::move(d));
  }
  return out;
}

Json ToJson(const SpatialRelations& r) {
  Json rel = Json::array();
  for (const auto& s : r.relations) {
    Json j = {
        {"from", s.from}, {"to", s.to}, {"relation", s.relation}, {"distance", Round4(s.distance)}};
    if (s.relation == "adjacent") j["gap"] = Round4(s.gap);
    rel.push_back(std::move(j));
  }
  Json above = Json::object();
  for (const auto& [base, chain] : r.stacked_above) above[base] = chain;
  return {{"spatial_relation_graph", rel}, {"clear", r.clear}, {"stacked_above", above}};
}

Json ToJson(const std::vector<ObjectDensity>& density) {
  Json map = Json::object();
  Json nearest = Json::object();
  for (const auto& d : density) {
    map[d.object] = Round4(d.density);
    nearest[d.object] = {{"object", d.nearest},
                         {"distance", Round4(d.nearest_distance)},
                         {"neighbours", d.neighbours}};
  }
  return {{"object_density_map", map}, {"nearest", nearest}};
}

std::string ToText(const SpatialRelations& r) {
  std::string out;
  for (const auto& s : r.relations) {
    if (s.relation == "under") continue;  // the inverse of an "on" line
    if (s.relation == "adjacent") {
      out += fmt::format("{} adjacent to {} (centres {:.3f} m apart, gap {:.3f} m)\n", s.from, s.to,
                         s.distance, s.gap);
    } else {
      out +=
          fmt::format("{} {} {} (centres {:.3f} m apart)\n", s.from, s.relation, s.to, s.distance);
    }
  }
  for (const auto& [base, chain] : r.stacked_above) {
    std::string list;
    for (const auto& c : chain) list += (list.empty() ? "" : ", ") + c;
    out += fmt::format("{} is covered by {} (bottom-up)\n", base, list);
  }
  std::string clear;
  for (const auto& c : r.clear) clear += (clear.empty() ? "" : ", ") + c;
  out += fmt::format("clear (nothing on top): {}\n", clear.empty() ? "none" : clear);
  return out;
}

std::string ToText(const std::vector<ObjectDensity>& density) {
  std::string out;
  for (const auto& d : density) {
    out += fmt::format("{}: density {:.2f}, {} neighbour{} within radius, nearest {} at {:.3f} m\n",
                       d.object, d.density, d.neighbours, d.neighbours == 1 ? "" : "s",
                       d.nearest.empty() ? "-" : d.nearest, d.nearest_distance);
  }
  return out;
}

}  // namespace ifl::agents
