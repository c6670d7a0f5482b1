// The rejection sampler the blocks scene generators share: object sites in a rectangle with a
// minimum xy spacing, a cap on draws per object, and whole-scene restarts on the same random
// stream (docs/blocks-tasks.md, "Scene rules").
#pragma once

#include <functional>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "sim/scene.h"

namespace ifl::blocks {

struct Region {
  double x_min, x_max, y_min, y_max;
};

struct Xy {
  double x = 0.0;
  double y = 0.0;
};

// Rejection sampler of object sites with a minimum xy spacing and a cap on draws.
class SiteSampler {
 public:
  explicit SiteSampler(double spacing) : spacing_(spacing) {}

  bool IsFree(Xy p) const;

  // Draws up to kMaxDrawsPerObject candidates in `region` and keeps the first that is free
  // and satisfies `accept`.
  Result<Xy> Draw(Rng& rng, const Region& region, std::string_view what,
                  const std::function<bool(Xy)>& accept = {});

  // Marks a site as taken without drawing it.
  void Add(Xy p) { sites_.push_back(p); }

 private:
  double spacing_;
  std::vector<Xy> sites_;
};

// Runs `attempt` until it succeeds, at most kMaxSceneAttempts times on the same stream.
Result<sim::Scene> WithRestarts(std::string_view task,
                                const std::function<Result<sim::Scene>(Rng&)>& attempt, Rng& rng);

// Fisher-Yates on the caller's stream.
template <typename T>
void Shuffle(std::vector<T>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) {
    std::swap(v[i - 1], v[rng.UniformInt(i)]);
  }
}

}  // namespace ifl::blocks
