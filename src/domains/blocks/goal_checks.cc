#include "domains/blocks/goal_checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "domains/blocks/scene_generators.h"

namespace ifl::blocks {

namespace {

// A block of the scene as it is after execution.
struct BlockView {
  std::string name;
  std::string color;
  Pose pose;
  double speed = 0.0;
  bool held = false;

  const Vec3& p() const { return pose.position; }
};

std::vector<BlockView> Blocks(const sim::Scene& scene, const sim::WorldState& state) {
  std::vector<BlockView> out;
  for (const sim::SceneObject& o : scene.objects) {
    if (o.kind != sim::ObjectKind::kBlock) continue;
    BlockView b{o.name, o.color, o.pose, 0.0, false};
    if (const sim::ObjectState* s = state.Find(o.name)) {
      b.pose = s->pose;
      b.speed = s->linear_velocity.norm();
    }
    b.held = state.held && *state.held == o.name;
    out.push_back(std::move(b));
  }
  return out;
}

double LevelZ(int level) { return kBlockRestZ + (level - 1) * sim::kBlockSize; }

double DistXy(const Vec3& a, const Vec3& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

Vec3 Mid(const Vec3& a, const Vec3& b) { return (a + b) / 2; }

// One measured quantity of a candidate arrangement and its allowed range. `what` is a fmt
// pattern over the names of members a and b ("{0}-{1} distance").
struct Term {
  const char* what;
  int a = 0;
  int b = 0;
  double value = 0.0;
  double lo = 0.0;
  double hi = 0.0;
  const char* unit = "m";
  bool report = false;  // quoted in the pass reason
  bool motion = false;  // a rest (speed) term: ranks after the geometric terms

  double Excess() const { return std::max(0.0, lo - value) + std::max(0.0, value - hi); }
};

using Members = std::vector<int>;  // indices into the candidate blocks

std::string TermText(const Term& t, const std::vector<BlockView>& blocks, const Members& m) {
  const std::string& na = blocks[m[t.a]].name;
  const std::string& nb = blocks[m[t.b]].name;
  return fmt::format("{} {:.3f} {}", fmt::format(fmt::runtime(t.what), na, nb), t.value, t.unit);
}

std::string TermFailText(const Term& t, const std::vector<BlockView>& blocks, const Members& m) {
  if (t.lo <= 0.0 && t.value > t.hi) {
    return fmt::format("{} (max {:.3f})", TermText(t, blocks, m), t.hi);
  }
  return fmt::format("{} (allowed {:.3f}-{:.3f})", TermText(t, blocks, m), t.lo, t.hi);
}

void AddLevel(std::vector<Term>& terms, int member, double z, int level) {
  static constexpr const char* kLevelWhat[] = {"", "{0} z (on the table)", "{0} z (level 2)",
                                               "{0} z (level 3)", "{0} z (level 4)"};
  terms.push_back({kLevelWhat[level], member, member, z, LevelZ(level) - kLevelTolerance,
                   LevelZ(level) + kLevelTolerance});
}

void AddRest(std::vector<Term>& terms, int member, const BlockView& b) {
  terms.push_back({"{0} speed", member, member, b.speed, 0.0, kRestSpeed, "m/s", false, true});
}

// Enumerates ordered selections (permutations) or increasing selections (combinations) of
// k of n indices.
void Enumerate(int n, int k, bool ordered, const std::function<void(const Members&)>& visit) {
  Members chosen;
  std::vector<bool> used(std::size_t(n), false);
  std::function<void(int)> rec = [&](int start) {
    if (int(chosen.size()) == k) {
      visit(chosen);
      return;
    }
    for (int i = ordered ? 0 : start; i < n; ++i) {
      if (used[std::size_t(i)]) continue;
      used[std::size_t(i)] = true;
      chosen.push_back(i);
      rec(i + 1);
      chosen.pop_back();
      used[std::size_t(i)] = false;
    }
  };
  rec(0);
}

// Finds the arrangement of k candidate blocks with the smallest total excess over its
// geometric terms (ties broken by the excess of the rest terms), and words the verdict: the
// reported measures when every term holds, else the worst-violated term of the closest arrangement.
GoalResult BestArrangement(std::string_view label, std::string_view needs,
                           const std::vector<BlockView>& blocks, int k, bool ordered,
                           const std::function<std::vector<Term>(const Members&)>& terms_of) {
  if (int(blocks.size()) < k) {
    return {false, fmt::format("{}: needs {} blocks ({}), the scene has {}", label, k, needs,
                               blocks.size())};
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::pair<double, double> best{kInf, kInf};
  Members best_members;
  std::vector<Term> best_terms;
  Enumerate(int(blocks.size()), k, ordered, [&](const Members& m) {
    std::vector<Term> terms = terms_of(m);
    std::pair<double, double> excess{0.0, 0.0};
    for (const Term& t : terms) (t.motion ? excess.second : excess.first) += t.Excess();
    if (excess < best) {
      best = excess;
      best_members = m;
      best_terms = std::move(terms);
    }
  });
  std::string names;
  for (int i : best_members) names += (names.empty() ? "" : ", ") + blocks[i].name;
  if (best.first == 0.0 && best.second == 0.0) {
    std::string measures;
    for (const Term& t : best_terms) {
      if (t.report) measures += (measures.empty() ? "" : ", ") + TermText(t, blocks, best_members);
    }
    return {true, fmt::format("{}: {} ({})", label, names, measures)};
  }
  // The worst geometric term, or the worst rest term when the geometry holds.
  const bool geometry_fails = best.first > 0.0;
  const Term* worst = nullptr;
  int failing = 0;
  for (const Term& t : best_terms) {
    if (t.Excess() > 0.0) ++failing;
    if (t.motion == geometry_fails) continue;
    if (worst == nullptr || t.Excess() > worst->Excess()) worst = &t;
  }
  return {false, fmt::format("{}: no {}; closest is {}, where {}{}", label, needs, names,
                             TermFailText(*worst, blocks, best_members),
                             failing > 1 ? fmt::format(" (and {} more)", failing - 1) : "")};
}

// Blocks that may take part in a structure: not held by the gripper.
std::vector<BlockView> FreeBlocks(const sim::Scene& scene, const sim::WorldState& state) {
  std::vector<BlockView> out = Blocks(scene, state);
  std::erase_if(out, [](const BlockView& b) { return b.held; });
  return out;
}

// Perpendicular distances of the points to their total-least-squares line in xy.
std::vector<double> LineResiduals(const std::vector<Vec3>& points) {
  double mx = 0.0;
  double my = 0.0;
  for (const Vec3& p : points) {
    mx += p.x();
    my += p.y();
  }
  mx /= double(points.size());
  my /= double(points.size());
  double sxx = 0.0;
  double syy = 0.0;
  double sxy = 0.0;
  for (const Vec3& p : points) {
    sxx += (p.x() - mx) * (p.x() - mx);
    syy += (p.y() - my) * (p.y() - my);
    sxy += (p.x() - mx) * (p.y() - my);
  }
  // Direction of the principal axis.
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  const double dx = std::cos(theta);
  const double dy = std::sin(theta);
  std::vector<double> out;
  for (const Vec3& p : points) out.push_back(std::abs(-(p.x() - mx) * dy + (p.y() - my) * dx));
  return out;
}

// Largest |offset| of the block's footprint corners from (cx, cy) along x and y.
std::pair<double, double> FootprintExtent(const Pose& pose, double cx, double cy) {
  double ex = 0.0;
  double ey = 0.0;
  const double h = sim::kBlockSize / 2;
  for (double sx : {-h, h}) {
    for (double sy : {-h, h}) {
      for (double sz : {-h, h}) {
        const Vec3 c = pose * Vec3(sx, sy, sz);
        ex = std::max(ex, std::abs(c.x() - cx));
        ey = std::max(ey, std::abs(c.y() - cy));
      }
    }
  }
  return {ex, ey};
}

GoalResult CheckSquare(std::string_view label, const sim::Scene& scene,
                       const sim::WorldState& state, bool forbid_stacking) {
  const sim::Fixture* square = FindPackingSquare(scene);
  if (square == nullptr) {
    return {false, fmt::format("{}: the scene has no '{}' fixture", label, kPackingSquareName)};
  }
  const std::vector<BlockView> blocks = Blocks(scene, state);
  if (blocks.empty()) return {false, fmt::format("{}: the scene has no blocks", label)};
  for (const BlockView& b : blocks) {
    if (b.held) return {false, fmt::format("{}: {} is still held by the gripper", label, b.name)};
  }
  const double cx = square->pose.position.x();
  const double cy = square->pose.position.y();
  const double half = square->half_extents.x();
  const double limit = half + kFootprintTolerance;
  const int n = int(blocks.size());
  Members all(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) all[std::size_t(i)] = i;
  std::vector<Term> terms;
  for (int i = 0; i < n; ++i) {
    const auto [ex, ey] = FootprintExtent(blocks[std::size_t(i)].pose, cx, cy);
    terms.push_back({"{0} footprint x offset from the square centre", i, i, ex, 0.0, limit});
    terms.push_back({"{0} footprint y offset from the square centre", i, i, ey, 0.0, limit});
    if (forbid_stacking) AddLevel(terms, i, blocks[std::size_t(i)].p().z(), 1);
    AddRest(terms, i, blocks[std::size_t(i)]);
  }
  const Term* worst = nullptr;
  double widest = 0.0;
  for (const Term& t : terms) {
    if (t.Excess() > 0.0 && (worst == nullptr || t.Excess() > worst->Excess())) worst = &t;
    if (std::string_view(t.unit) == "m" &&
        std::string_view(t.what).find("footprint") != std::string_view::npos) {
      widest = std::max(widest, t.value);
    }
  }
  if (worst != nullptr) {
    return {false, fmt::format("{}: {}", label, TermFailText(*worst, blocks, all))};
  }
  return {true, fmt::format("{}: all {} blocks inside the {:.2f} m square (widest footprint "
                            "offset {:.3f} m, limit {:.3f}){}",
                            label, n, 2 * half, widest, limit,
                            forbid_stacking ? ", none on another" : "")};
}

const sim::SceneObject* FindBowl(const sim::Scene& scene, std::string_view color) {
  for (const sim::SceneObject& o : scene.objects) {
    if (o.kind == sim::ObjectKind::kBowl && o.color == color) return &o;
  }
  return nullptr;
}

}  // namespace

GoalResult CheckPyramid(const sim::Scene& scene, const sim::WorldState& state) {
  const std::vector<BlockView> blocks = FreeBlocks(scene, state);
  return BestArrangement("pyramid", "two adjacent table blocks with a third on both", blocks, 3,
                         true, [&](const Members& m) {
                           const Vec3& a = blocks[m[0]].p();
                           const Vec3& b = blocks[m[1]].p();
                           const Vec3& t = blocks[m[2]].p();
                           std::vector<Term> terms;
                           AddLevel(terms, 0, a.z(), 1);
                           AddLevel(terms, 1, b.z(), 1);
                           AddLevel(terms, 2, t.z(), 2);
                           terms.push_back({"{0}-{1} distance", 0, 1, DistXy(a, b),
                                            kBaseDistanceMin, kBaseDistanceMax, "m", true});
                           terms.push_back({"top offset from the {0}-{1} midpoint", 0, 1,
                                            DistXy(t, Mid(a, b)), 0.0, kTopOffsetMax, "m", true});
                           for (int i = 0; i < 3; ++i) AddRest(terms, i, blocks[m[i]]);
                           return terms;
                         });
}

GoalResult CheckLine(const sim::Scene& scene, const sim::WorldState& state) {
  const std::vector<BlockView> blocks = FreeBlocks(scene, state);
  return BestArrangement("line", "five table blocks on one straight line", blocks, 5, false,
                         [&](const Members& m) {
                           std::vector<Vec3> points;
                           for (int i : m) points.push_back(blocks[i].p());
                           const std::vector<double> r = LineResiduals(points);
                           std::vector<Term> terms;
                           double worst = 0.0;
                           int worst_i = 0;
                           for (int i = 0; i < 5; ++i) {
                             AddLevel(terms, i, points[std::size_t(i)].z(), 1);
                             terms.push_back({"{0} distance from the fitted line", i, i,
                                              r[std::size_t(i)], 0.0, kLineResidualMax});
                             AddRest(terms, i, blocks[m[i]]);
                             if (r[std::size_t(i)] >= worst) {
                               worst = r[std::size_t(i)];
                               worst_i = i;
                             }
                           }
                           terms.push_back({"largest distance from the fitted line ({0})", worst_i,
                                            worst_i, worst, 0.0, kLineResidualMax, "m", true});
                           return terms;
                         });
}

GoalResult CheckPacking(const sim::Scene& scene, const sim::WorldState& state) {
  return CheckSquare("packing", scene, state, /*forbid_stacking=*/false);
}

GoalResult CheckUnstack(const sim::Scene& scene, const sim::WorldState& state) {
  const sim::SceneObject* bowl = FindBowl(scene, "green");
  if (bowl == nullptr) return {false, "unstack: the scene has no green bowl"};
  std::vector<BlockView> greens = Blocks(scene, state);
  std::erase_if(greens, [](const BlockView& b) { return b.color != "green"; });
  if (greens.empty()) return {false, "unstack: the scene has no green block"};
  for (const BlockView& b : greens) {
    if (b.held) return {false, fmt::format("unstack: {} (green block) is still held", b.name)};
  }
  const Vec3& c = bowl->pose.position;
  return BestArrangement(
      "unstack", "green block resting in the green bowl", greens, 1, false, [&](const Members& m) {
        const BlockView& g = greens[m[0]];
        std::vector<Term> terms;
        terms.push_back({"{0} distance from the green bowl centre", 0, 0, DistXy(g.p(), c), 0.0,
                         kBowlRadius, "m", true});
        terms.push_back({"{0} z", 0, 0, g.p().z(), kInBowlZMin, kInBowlZMax, "m", true});
        AddRest(terms, 0, g);
        return terms;
      });
}

GoalResult CheckPyramid6(const sim::Scene& scene, const sim::WorldState& state) {
  const std::vector<BlockView> blocks = FreeBlocks(scene, state);
  // Members: 0, 1, 2 the base row (1 in the middle), 3 on 0-1, 4 on 1-2, 5 on 3-4.
  return BestArrangement(
      "pyramid-6", "3-2-1 pyramid of six blocks", blocks, 6, true, [&](const Members& m) {
        auto p = [&](int i) -> const Vec3& { return blocks[m[std::size_t(i)]].p(); };
        std::vector<Term> terms;
        for (int i = 0; i < 3; ++i) AddLevel(terms, i, p(i).z(), 1);
        AddLevel(terms, 3, p(3).z(), 2);
        AddLevel(terms, 4, p(4).z(), 2);
        AddLevel(terms, 5, p(5).z(), 3);
        terms.push_back({"{0}-{1} distance", 0, 1, DistXy(p(0), p(1)), kBaseDistanceMin,
                         kBaseDistanceMax, "m", true});
        terms.push_back({"{0}-{1} distance", 1, 2, DistXy(p(1), p(2)), kBaseDistanceMin,
                         kBaseDistanceMax, "m", true});
        // In a row: the outer bases at least 0.07 m apart (the middle angle is >= ~120 deg).
        terms.push_back({"{0}-{1} distance (row)", 0, 2, DistXy(p(0), p(2)), 2 * kBaseDistanceMin,
                         2 * kBaseDistanceMax});
        terms.push_back({"{0} offset from the {1} pair midpoint", 3, 0,
                         DistXy(p(3), Mid(p(0), p(1))), 0.0, kTopOffsetMax});
        terms.push_back({"{0} offset from the {1} pair midpoint", 4, 1,
                         DistXy(p(4), Mid(p(1), p(2))), 0.0, kTopOffsetMax});
        terms.push_back({"{0} offset from the {1} pair midpoint", 5, 3,
                         DistXy(p(5), Mid(p(3), p(4))), 0.0, kTopOffsetMax, "m", true});
        for (int i = 0; i < 6; ++i) AddRest(terms, i, blocks[m[std::size_t(i)]]);
        return terms;
      });
}

GoalResult CheckTower4(const sim::Scene& scene, const sim::WorldState& state) {
  const std::vector<BlockView> blocks = FreeBlocks(scene, state);
  return BestArrangement("tower-4", "tower of four blocks", blocks, 4, true, [&](const Members& m) {
    std::vector<Term> terms;
    const Vec3& base = blocks[m[0]].p();
    for (int i = 0; i < 4; ++i) {
      const Vec3& q = blocks[m[std::size_t(i)]].p();
      AddLevel(terms, i, q.z(), i + 1);
      if (i > 0) {
        terms.push_back({"{0} offset from the bottom block {1}", i, 0, DistXy(q, base), 0.0,
                         kTowerOffsetMax, "m", i == 3});
      }
      AddRest(terms, i, blocks[m[std::size_t(i)]]);
    }
    return terms;
  });
}

GoalResult CheckPackingTight(const sim::Scene& scene, const sim::WorldState& state) {
  return CheckSquare("packing-tight", scene, state, /*forbid_stacking=*/true);
}

GoalResult CheckLineCluttered(const sim::Scene& scene, const sim::WorldState& state) {
  const std::vector<BlockView> blocks = FreeBlocks(scene, state);
  return BestArrangement(
      "line-cluttered", "five table blocks on y = -0.5", blocks, 5, false, [&](const Members& m) {
        std::vector<Term> terms;
        double worst = 0.0;
        int worst_i = 0;
        for (int i = 0; i < 5; ++i) {
          const Vec3& q = blocks[m[std::size_t(i)]].p();
          const double d = std::abs(q.y() - kClutteredLineY);
          AddLevel(terms, i, q.z(), 1);
          terms.push_back({"{0} distance from y = -0.5", i, i, d, 0.0, kLineResidualMax});
          AddRest(terms, i, blocks[m[std::size_t(i)]]);
          if (d >= worst) {
            worst = d;
            worst_i = i;
          }
        }
        terms.push_back({"largest distance from y = -0.5 ({0})", worst_i, worst_i, worst, 0.0,
                         kLineResidualMax, "m", true});
        return terms;
      });
}

GoalResult CheckReachCorner(const sim::Scene& scene, const sim::WorldState& state) {
  std::vector<BlockView> greens = Blocks(scene, state);
  std::erase_if(greens, [](const BlockView& b) { return b.color != "green"; });
  if (greens.empty()) return {false, "reach-corner: the scene has no green block"};
  for (const BlockView& b : greens) {
    if (b.held) return {false, fmt::format("reach-corner: {} is still held", b.name)};
  }
  return BestArrangement(
      "reach-corner", "green block in the far-left corner", greens, 1, false,
      [&](const Members& m) {
        const BlockView& g = greens[m[0]];
        std::vector<Term> terms;
        terms.push_back({"{0} distance from the x = -0.3 edge", 0, 0, g.p().x() - sim::kTableXMin,
                         0.0, kCornerDistanceMax, "m", true});
        terms.push_back({"{0} distance from the y = -0.8 edge", 0, 0, g.p().y() - sim::kTableYMin,
                         0.0, kCornerDistanceMax, "m", true});
        AddLevel(terms, 0, g.p().z(), 1);
        AddRest(terms, 0, g);
        return terms;
      });
}

}  // namespace ifl::blocks
