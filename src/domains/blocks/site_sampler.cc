#include "domains/blocks/site_sampler.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "domains/blocks/scene_generators.h"

namespace ifl::blocks {

bool SiteSampler::IsFree(Xy p) const {
  return std::ranges::all_of(sites_,
                             [&](Xy s) { return std::hypot(p.x - s.x, p.y - s.y) > spacing_; });
}

Result<Xy> SiteSampler::Draw(Rng& rng, const Region& region, std::string_view what,
                             const std::function<bool(Xy)>& accept) {
  for (int i = 0; i < kMaxDrawsPerObject; ++i) {
    Xy p{rng.Uniform(region.x_min, region.x_max), rng.Uniform(region.y_min, region.y_max)};
    if (IsFree(p) && (!accept || accept(p))) {
      sites_.push_back(p);
      return p;
    }
  }
  return MakeError(ErrorCode::kInternal,
                   fmt::format("could not place {} {} m from every other object in {} draws", what,
                               spacing_, kMaxDrawsPerObject));
}

Result<sim::Scene> WithRestarts(std::string_view task,
                                const std::function<Result<sim::Scene>(Rng&)>& attempt, Rng& rng) {
  Error last;
  for (int i = 0; i < kMaxSceneAttempts; ++i) {
    auto scene = attempt(rng);
    if (scene) return scene;
    last = scene.error();
  }
  return MakeError(ErrorCode::kInternal,
                   fmt::format("{} scene: no layout found in {} attempts (last: {})", task,
                               kMaxSceneAttempts, last.message));
}

}  // namespace ifl::blocks
