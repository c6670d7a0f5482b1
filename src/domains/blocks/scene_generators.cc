#include "domains/blocks/scene_generators.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "core/check.h"
#include "domains/blocks/colors.h"
#include "domains/blocks/site_sampler.h"

namespace ifl::blocks {

namespace {

using sim::ObjectKind;

constexpr Region kSpawnRegion{kSpawnXMin, kSpawnXMax, kSpawnYMin, kSpawnYMax};

ObjectSpec Block(std::string color) { return {std::move(color), ObjectKind::kBlock}; }
ObjectSpec Bowl(std::string color) { return {std::move(color), ObjectKind::kBowl}; }

double RestZ(ObjectKind kind, int level = 1) {
  return kind == ObjectKind::kBowl ? kBowlZ : kBlockRestZ + (level - 1) * sim::kBlockSize;
}

sim::Fixture SquareFixture(double half) {
  sim::Fixture f;
  f.name = kPackingSquareName;
  f.pose = Pose::Translation(Vec3(kTableCenterX, kTableCenterY, 0.0));
  f.half_extents = Vec3(half, half, kSquareHalfHeight);
  f.rgba = {0.6, 0.6, 0.6, 1.0};
  f.collides = true;
  return f;
}

// True when a block footprint centred at p overlaps the square of half width `half`.
bool OverlapsSquare(Xy p, double half, double margin = 0.0) {
  const double reach = half + sim::kBlockSize / 2 + margin;
  return std::abs(p.x - kTableCenterX) < reach && std::abs(p.y - kTableCenterY) < reach;
}

void Recolor(sim::SceneObject& o, const std::string& color) {
  o.color = color;
  const auto rgba = ColorRgba(color);
  IFL_CHECK(rgba.has_value(), "unknown colour {}", color);
  o.rgba = *rgba;
}

std::string ObjectName(int index) { return fmt::format("object_{}", index); }

}  // namespace

sim::SceneObject MakeObject(int index, const ObjectSpec& spec, double x, double y, double z) {
  sim::SceneObject o;
  o.name = ObjectName(index);
  o.kind = spec.kind;
  Recolor(o, spec.color);
  o.pose = Pose::Translation(Vec3(x, y, z));
  return o;
}

Result<sim::Scene> GenerateSpreadScene(const std::vector<ObjectSpec>& specs, double spacing,
                                       Rng& rng) {
  return WithRestarts(
      "spread",
      [&](Rng& r) -> Result<sim::Scene> {
        SiteSampler sampler(spacing);
        sim::Scene scene;
        for (std::size_t i = 0; i < specs.size(); ++i) {
          IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(r, kSpawnRegion, ObjectName(int(i))));
          scene.objects.push_back(MakeObject(int(i), specs[i], p.x, p.y, RestZ(specs[i].kind)));
        }
        return scene;
      },
      rng);
}

Result<sim::Scene> GenerateLineHardScene(Rng& rng) {
  return GenerateSpreadScene(
      {Bowl("green"), Bowl("blue"), Bowl("red"), Block("yellow"), Block("green"), Block("blue"),
       Block("red"), Block("green"), Block("blue")},
      kSpreadSpacing, rng);
}

Result<sim::Scene> GeneratePackingScene(Rng& rng) {
  IFL_ASSIGN_OR_RETURN(
      sim::Scene scene,
      GenerateSpreadScene(std::vector<ObjectSpec>(5, Block("red")), kSpreadSpacing, rng));
  // Blocks spawned over the square rest on its top (z = 0.0015) instead of the table.
  for (sim::SceneObject& o : scene.objects) {
    const Xy p{o.pose.position.x(), o.pose.position.y()};
    if (OverlapsSquare(p, kPackingSquareHalf)) {
      o.pose.position.z() = kBlockRestZ + kSquareHalfHeight;  // square top at z = 0.0015
    }
  }
  scene.fixtures.push_back(SquareFixture(kPackingSquareHalf));
  return scene;
}

namespace {

struct StackState {
  int level = 1;              // 1 = on the table
  bool clear = true;          // nothing on top
  bool has_block_on = false;  // a block was stacked on it ("bottom" in the protocol)
};

}  // namespace

Result<sim::Scene> GenerateUnstackScene(Rng& rng) {
  return WithRestarts(
      "unstack",
      [](Rng& r) -> Result<sim::Scene> {
        std::vector<ObjectSpec> specs = {Block("yellow"), Block("blue"),  Block("pink"),
                                         Block("orange"), Block("brown"), Block("teal"),
                                         Bowl("green")};
        Shuffle(specs, r);
        SiteSampler sampler(kStackSpacing);
        sim::Scene scene;
        std::vector<StackState> state(specs.size());
        bool any_bottom = false;
        for (std::size_t i = 0; i < specs.size(); ++i) {
          const int index = int(i);
          if (specs[i].kind == ObjectKind::kBlock) {
            const bool stack = !any_bottom || r.Uniform() < 0.5;
            // Bases: clear blocks below the third level (the protocol's refused 3rd-level base
            // kept its "bottom" label; here it is simply not a candidate).
            std::vector<std::size_t> bases;
            for (std::size_t j = 0; j < i; ++j) {
              if (specs[j].kind == ObjectKind::kBlock && state[j].clear && state[j].level < 3) {
                bases.push_back(j);
              }
            }
            if (stack && !bases.empty()) {
              const std::size_t base = bases[r.UniformInt(bases.size())];
              state[base].clear = false;
              state[base].has_block_on = true;
              any_bottom = true;
              state[i].level = state[base].level + 1;
              const Vec3& b = scene.objects[base].pose.position;
              scene.objects.push_back(MakeObject(index, specs[i], b.x(), b.y(),
                                                 RestZ(ObjectKind::kBlock, state[i].level)));
              continue;
            }
          }
          IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(r, kSpawnRegion, ObjectName(index)));
          scene.objects.push_back(MakeObject(index, specs[i], p.x, p.y, RestZ(specs[i].kind)));
        }
        // The target: one block with a block on top, chosen in creation order.
        std::vector<std::size_t> bottoms;
        for (std::size_t j = 0; j < specs.size(); ++j) {
          if (state[j].has_block_on) bottoms.push_back(j);
        }
        IFL_CHECK(!bottoms.empty(), "the second block always stacks");
        Recolor(scene.objects[bottoms[r.UniformInt(bottoms.size())]], "green");
        return scene;
      },
      rng);
}

namespace {

// Appends a stack of blocks (bottom first) at p.
void AddStack(sim::Scene& scene, const std::vector<std::string>& colors, Xy p) {
  for (std::size_t level = 0; level < colors.size(); ++level) {
    const int index = int(scene.objects.size());
    scene.objects.push_back(MakeObject(index, Block(colors[level]), p.x, p.y,
                                       RestZ(ObjectKind::kBlock, int(level) + 1)));
  }
}

void AddAt(sim::Scene& scene, const ObjectSpec& spec, Xy p) {
  const int index = int(scene.objects.size());
  scene.objects.push_back(MakeObject(index, spec, p.x, p.y, RestZ(spec.kind)));
}

// A slightly wider region than the protocol's spawn area, still clear of the table edges.
constexpr Region kWideRegion{-0.23, 0.23, -0.73, -0.27};

}  // namespace

Result<sim::Scene> GenerateUnstackDeepScene(Rng& rng) {
  return WithRestarts(
      "unstack-deep",
      [](Rng& r) -> Result<sim::Scene> {
        SiteSampler sampler(kStackSpacing);
        sim::Scene scene;
        for (const char* color : {"green", "blue", "red"}) {
          IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(r, kWideRegion, fmt::format("{} bowl", color)));
          AddAt(scene, Bowl(color), p);
        }
        std::vector<std::string> others = {"yellow", "blue", "pink",  "orange",
                                           "brown",  "teal", "purple"};
        Shuffle(others, r);
        IFL_ASSIGN_OR_RETURN(Xy deep, sampler.Draw(r, kWideRegion, "the green stack"));
        AddStack(scene, {"green", others[0], others[1], others[2]}, deep);
        IFL_ASSIGN_OR_RETURN(Xy s2, sampler.Draw(r, kWideRegion, "the second stack"));
        AddStack(scene, {others[3], others[4]}, s2);
        IFL_ASSIGN_OR_RETURN(Xy s3, sampler.Draw(r, kWideRegion, "the third stack"));
        AddStack(scene, {others[5], others[6]}, s3);
        return scene;
      },
      rng);
}

Result<sim::Scene> GenerateTower4Scene(Rng& rng) {
  return WithRestarts(
      "tower-4",
      [](Rng& r) -> Result<sim::Scene> {
        SiteSampler sampler(kSpreadSpacing);
        sim::Scene scene;
        for (const char* color : {"blue", "red"}) {
          IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(r, kSpawnRegion, fmt::format("{} bowl", color)));
          AddAt(scene, Bowl(color), p);
        }
        std::vector<std::string> colors = {"red", "blue", "yellow", "green"};
        Shuffle(colors, r);
        // Three sites; the fourth block sits on one of the first three.
        std::vector<Xy> sites;
        for (int i = 0; i < 3; ++i) {
          IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(r, kSpawnRegion, fmt::format("block {}", i)));
          sites.push_back(p);
        }
        const std::size_t under = r.UniformInt(3);
        for (std::size_t i = 0; i < 3; ++i) {
          if (i == under) {
            AddStack(scene, {colors[i], colors[3]}, sites[i]);
          } else {
            AddStack(scene, {colors[i]}, sites[i]);
          }
        }
        return scene;
      },
      rng);
}

Result<sim::Scene> GeneratePackingTightScene(Rng& rng) {
  return WithRestarts(
      "packing-tight",
      [](Rng& r) -> Result<sim::Scene> {
        // Nine sites 0.10 m apart, every footprint at least 3 cm clear of the square.
        constexpr double kSpacing = 0.10;
        constexpr Region kRegion{-0.25, 0.25, -0.75, -0.25};
        SiteSampler sampler(kSpacing);
        sim::Scene scene;
        std::vector<std::string> colors = ColorNames();
        Shuffle(colors, r);
        for (const std::string& color : colors) {
          IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(r, kRegion, color + " block", [](Xy q) {
            return !OverlapsSquare(q, kTightSquareHalf, 0.03);
          }));
          AddAt(scene, Block(color), p);
        }
        scene.fixtures.push_back(SquareFixture(kTightSquareHalf));
        return scene;
      },
      rng);
}

Result<sim::Scene> GenerateLineClutteredScene(Rng& rng) {
  return WithRestarts(
      "line-cluttered",
      [](Rng& r) -> Result<sim::Scene> {
        SiteSampler sampler(kSpreadSpacing);
        sim::Scene scene;
        // One bowl on the line near the middle, two beside it (0.09-0.11 m off the line).
        IFL_ASSIGN_OR_RETURN(Xy on, sampler.Draw(r, {-0.06, 0.06, -0.51, -0.49}, "the line bowl"));
        AddAt(scene, Bowl("green"), on);
        for (const char* color : {"blue", "red"}) {
          const double side = r.Uniform() < 0.5 ? -1.0 : 1.0;
          const double dy = side * r.Uniform(0.09, 0.11);
          IFL_ASSIGN_OR_RETURN(Xy p,
                               sampler.Draw(r, {-0.2, 0.2, kTableCenterY + dy, kTableCenterY + dy},
                                            fmt::format("{} bowl", color)));
          AddAt(scene, Bowl(color), p);
        }
        std::vector<std::string> colors = {"yellow", "green", "blue", "red", "orange", "purple"};
        Shuffle(colors, r);
        for (std::size_t i = 0; i < colors.size(); ++i) {
          // The first two blocks sit on the line, the others at least 0.1 m off it.
          const bool on_line = i < 2;
          const Region region =
              on_line ? Region{-0.26, 0.26, -0.505, -0.495} : Region{-0.24, 0.24, -0.74, -0.26};
          IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(r, region, colors[i] + " block", [on_line](Xy q) {
            return on_line || std::abs(q.y - kTableCenterY) > 0.1;
          }));
          AddAt(scene, Block(colors[i]), p);
        }
        return scene;
      },
      rng);
}

Result<sim::Scene> GenerateReachCornerScene(Rng& rng) {
  return WithRestarts(
      "reach-corner",
      [](Rng& r) -> Result<sim::Scene> {
        SiteSampler sampler(kSpreadSpacing);
        sim::Scene scene;
        for (const char* color : {"green", "blue", "red"}) {
          IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(r, kSpawnRegion, fmt::format("{} bowl", color)));
          AddAt(scene, Bowl(color), p);
        }
        IFL_ASSIGN_OR_RETURN(
            Xy g, sampler.Draw(r, {0.05, kSpawnXMax, kSpawnYMin, kSpawnYMax}, "green block"));
        AddAt(scene, Block("green"), g);
        for (const char* color : {"yellow", "blue", "red"}) {
          IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(r, kSpawnRegion, fmt::format("{} block", color)));
          AddAt(scene, Block(color), p);
        }
        return scene;
      },
      rng);
}

const sim::Fixture* FindPackingSquare(const sim::Scene& scene) {
  for (const sim::Fixture& f : scene.fixtures) {
    if (f.name == kPackingSquareName) return &f;
  }
  return nullptr;
}

}  // namespace ifl::blocks
