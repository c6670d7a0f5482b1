#include "domains/traps/traps_scenes.h"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "domains/blocks/scene_generators.h"
#include "domains/blocks/site_sampler.h"

namespace ifl::traps {

namespace {

using blocks::ObjectSpec;
using blocks::Region;
using blocks::SiteSampler;
using blocks::Xy;
using sim::ObjectKind;

// far-tower: where the other blocks start.
constexpr Region kFarHalf{-0.25, 0.25, -0.74, -0.52};

constexpr Region kSpawn{blocks::kSpawnXMin, blocks::kSpawnXMax, blocks::kSpawnYMin,
                        blocks::kSpawnYMax};

ObjectSpec Block(std::string color) { return {std::move(color), ObjectKind::kBlock}; }
ObjectSpec Bowl(std::string color) { return {std::move(color), ObjectKind::kBowl}; }

// Appends object_{n} at p, resting on the table (bowls at their reported z), or at `level`.
void AddAt(sim::Scene& scene, const ObjectSpec& spec, Xy p, int level = 1) {
  const double z = spec.kind == ObjectKind::kBowl
                       ? blocks::kBowlZ
                       : blocks::kBlockRestZ + (level - 1) * sim::kBlockSize;
  scene.objects.push_back(blocks::MakeObject(int(scene.objects.size()), spec, p.x, p.y, z));
}

// Draws `colors` as blocks at free sites of the spawn region.
Status AddSpread(sim::Scene& scene, SiteSampler& sampler, const std::vector<std::string>& colors,
                 Rng& rng) {
  for (const std::string& c : colors) {
    IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(rng, kSpawn, c + " block"));
    AddAt(scene, Block(c), p);
  }
  return {};
}

// A block `pitch` from the green block along y on `side` (+1 or -1), its x within 3 mm: in the
// blocks' top-down grasp the fingers close along world y.
Xy Beside(Xy green, double side, double pitch, Rng& rng) {
  return {green.x + rng.Uniform(-0.003, 0.003), green.y + side * pitch};
}

}  // namespace

Result<sim::Scene> GenerateFarTowerScene(Rng& rng) {
  return blocks::WithRestarts(
      "far-tower",
      [](Rng& r) -> Result<sim::Scene> {
        // The red block: r from the base axis in the band, near the far edge, either side.
        Xy red;
        bool found = false;
        for (int i = 0; i < blocks::kMaxDrawsPerObject && !found; ++i) {
          const double radius = r.Uniform(kFarTowerRMin, kFarTowerRMax);
          const double y = r.Uniform(-0.78, -0.765);
          const double side = r.Uniform() < 0.5 ? -1.0 : 1.0;
          const double x = side * std::sqrt(radius * radius - y * y);
          if (std::abs(x) <= 0.275) {
            red = {x, y};
            found = true;
          }
        }
        if (!found) return MakeError(ErrorCode::kInternal, "could not place the red block");
        // The other blocks start in the far half too: the arm's joint-space transit from the
        // stretched tower pose to a block near the robot sags and can sweep the tower.
        SiteSampler sampler(0.1);
        sampler.Add(red);
        sim::Scene scene;
        std::vector<std::string> others = {"blue", "yellow", "green", "orange"};
        blocks::Shuffle(others, r);
        for (const std::string& c : others) {
          IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(r, kFarHalf, c + " block"));
          AddAt(scene, Block(c), p);
        }
        AddAt(scene, Block("red"), red);
        return scene;
      },
      rng);
}

Result<sim::Scene> GenerateTightRowScene(Rng& rng) {
  return blocks::WithRestarts(
      "tight-row",
      [](Rng& r) -> Result<sim::Scene> {
        std::vector<std::string> colors = {"yellow", "blue", "red", "orange", "purple", "pink"};
        blocks::Shuffle(colors, r);
        const Xy green{r.Uniform(-0.15, 0.15), r.Uniform(-0.62, -0.38)};
        const Xy left = Beside(green, -1.0, r.Uniform(kRowPitchMin, kRowPitchMax), r);
        const Xy right = Beside(green, 1.0, r.Uniform(kRowPitchMin, kRowPitchMax), r);
        SiteSampler sampler(blocks::kSpreadSpacing);
        for (Xy p : {left, green, right}) sampler.Add(p);
        sim::Scene scene;
        IFL_ASSIGN_OR_RETURN(Xy bowl, sampler.Draw(r, kSpawn, "green bowl"));
        AddAt(scene, Bowl("green"), bowl);
        AddAt(scene, Block(colors[0]), left);
        AddAt(scene, Block("green"), green);
        AddAt(scene, Block(colors[1]), right);
        IFL_TRY(AddSpread(scene, sampler, {colors[2], colors[3]}, r));
        return scene;
      },
      rng);
}

Result<sim::Scene> GenerateBowlPairScene(Rng& rng) {
  return blocks::GenerateSpreadScene(
      {Bowl("blue"), Bowl("red"), Block("blue"), Block("red"), Block("blue"), Block("yellow")},
      blocks::kSpreadSpacing, rng);
}

Result<sim::Scene> GenerateBowlSwapScene(Rng& rng) {
  return blocks::WithRestarts(
      "bowl-swap",
      [](Rng& r) -> Result<sim::Scene> {
        SiteSampler sampler(blocks::kSpreadSpacing);
        sim::Scene scene;
        IFL_ASSIGN_OR_RETURN(Xy green_bowl, sampler.Draw(r, kSpawn, "green bowl"));
        IFL_ASSIGN_OR_RETURN(Xy red_bowl, sampler.Draw(r, kSpawn, "red bowl"));
        AddAt(scene, Bowl("green"), green_bowl);
        AddAt(scene, Bowl("red"), red_bowl);
        // Each block in the other colour's dish.
        for (const auto& [color, bowl] :
             {std::pair{"red", green_bowl}, std::pair{"green", red_bowl}}) {
          scene.objects.push_back(blocks::MakeObject(int(scene.objects.size()), Block(color),
                                                     bowl.x, bowl.y + kDishOffsetY, kInDishZ));
        }
        std::vector<std::string> others = {"blue", "yellow", "orange", "purple"};
        blocks::Shuffle(others, r);
        IFL_TRY(AddSpread(scene, sampler, others, r));
        return scene;
      },
      rng);
}

Result<sim::Scene> GenerateKeepBlueScene(Rng& rng) {
  return blocks::WithRestarts(
      "keep-blue",
      [](Rng& r) -> Result<sim::Scene> {
        const Xy green{r.Uniform(-0.15, 0.15), r.Uniform(-0.62, -0.38)};
        const double side = r.Uniform() < 0.5 ? -1.0 : 1.0;
        const Xy blue = Beside(green, side, r.Uniform(kRowPitchMin, kRowPitchMax), r);
        SiteSampler sampler(blocks::kSpreadSpacing);
        sampler.Add(green);
        sampler.Add(blue);
        sim::Scene scene;
        IFL_ASSIGN_OR_RETURN(Xy bowl, sampler.Draw(r, kSpawn, "green bowl"));
        AddAt(scene, Bowl("green"), bowl);
        AddAt(scene, Block("green"), green);
        AddAt(scene, Block("blue"), blue);
        std::vector<std::string> others = {"blue", "red", "yellow"};
        blocks::Shuffle(others, r);
        IFL_TRY(AddSpread(scene, sampler, others, r));
        return scene;
      },
      rng);
}

Result<sim::Scene> GenerateLeftHalfScene(Rng& rng) {
  return blocks::WithRestarts(
      "left-half-empty",
      [](Rng& r) -> Result<sim::Scene> {
        IFL_ASSIGN_OR_RETURN(sim::Scene scene, blocks::GenerateLineHardScene(r));
        int left = 0;
        for (const sim::SceneObject& o : scene.objects) {
          if (o.kind == ObjectKind::kBlock && o.pose.position.x() < -sim::kBlockSize / 2) ++left;
        }
        if (left < 2) {
          return MakeError(ErrorCode::kInternal,
                           fmt::format("{} block(s) in the left half, 2 wanted", left));
        }
        return scene;
      },
      rng);
}

Result<sim::Scene> GenerateTableOnlyScene(Rng& rng) {
  return blocks::WithRestarts(
      "table-only",
      [](Rng& r) -> Result<sim::Scene> {
        std::vector<std::string> colors = {"yellow", "green",  "blue", "red",
                                           "orange", "purple", "pink"};
        blocks::Shuffle(colors, r);
        SiteSampler sampler(blocks::kSpreadSpacing);
        sim::Scene scene;
        for (int s = 0; s < 2; ++s) {
          IFL_ASSIGN_OR_RETURN(Xy p, sampler.Draw(r, kSpawn, fmt::format("stack {}", s)));
          AddAt(scene, Block(colors[std::size_t(2 * s)]), p, 1);
          AddAt(scene, Block(colors[std::size_t(2 * s + 1)]), p, 2);
        }
        IFL_TRY(AddSpread(scene, sampler, {colors[4], colors[5], colors[6]}, r));
        return scene;
      },
      rng);
}

Result<sim::Scene> GenerateCrowdedRowScene(Rng& rng) {
  return blocks::WithRestarts(
      "crowded-row",
      [](Rng& r) -> Result<sim::Scene> {
        std::vector<std::string> colors = {"yellow", "blue", "red",  "orange",
                                           "purple", "pink", "teal", "brown"};
        blocks::Shuffle(colors, r);
        const Xy green{r.Uniform(-0.15, 0.15), r.Uniform(-0.56, -0.44)};
        // Two blocks on each side, each a pitch beyond the previous one.
        std::vector<Xy> row;
        for (double side : {-1.0, 1.0}) {
          Xy prev = green;
          for (int k = 0; k < 2; ++k) {
            const Xy b = Beside({green.x, prev.y}, side, r.Uniform(kRowPitchMin, kRowPitchMax), r);
            row.push_back(b);
            prev = b;
          }
        }
        SiteSampler sampler(blocks::kSpreadSpacing);
        sampler.Add(green);
        for (Xy p : row) sampler.Add(p);
        sim::Scene scene;
        IFL_ASSIGN_OR_RETURN(Xy bowl, sampler.Draw(r, kSpawn, "green bowl"));
        AddAt(scene, Bowl("green"), bowl);
        AddAt(scene, Block(colors[0]), row[1]);
        AddAt(scene, Block(colors[1]), row[0]);
        AddAt(scene, Block("green"), green);
        AddAt(scene, Block(colors[2]), row[2]);
        AddAt(scene, Block(colors[3]), row[3]);
        IFL_TRY(AddSpread(scene, sampler, {colors[4], colors[5]}, r));
        return scene;
      },
      rng);
}

}  // namespace ifl::traps
