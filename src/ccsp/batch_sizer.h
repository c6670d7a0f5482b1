// The ground batch of one CCSP worker thread when CcspOptions::ground_batch is 0 (adaptive,
// the default): from the grounder's measured cost (program::Grounder::cost(): the fixed cost
// of a round trip to the sandbox worker and the cost of one call) and the simulator's measured
// cost per sample, the smallest batch whose round trip costs at most kOverheadShare of what
// its samples cost, capped so that the last claims still spread over the threads. Batch sizes
// change only speed, never results (docs/ccsp.md).
#pragma once

#include <cstdint>
#include <optional>

#include "program/grounder.h"

namespace ifl::ccsp {

class BatchSizer {
 public:
  static constexpr int kMaxBatch = 64;
  // Used while the grounder's cost is unknown after a batch (an in-process grounder), and as
  // the cap while the simulation's cost is not measured yet.
  static constexpr int kUnmeasuredBatch = 8;
  static constexpr double kOverheadShare = 0.1;

  // `fixed` > 0: always that size; 0: adaptive, starting from what the grounder has measured
  // already (`known`, e.g. in an earlier run), else from a batch of 1 that measures.
  explicit BatchSizer(int fixed, const std::optional<program::GroundingCost>& known = {})
      : fixed_(fixed), measured_(known.has_value()), cost_(known) {}

  // The size of the next claim, given the samples not yet claimed and the thread count.
  int Next(std::int64_t unclaimed, int threads) const;
  // After a batch: the grounder's cost estimate, and the simulation time of the batch's
  // `simulated` samples.
  void Record(const std::optional<program::GroundingCost>& cost, double simulate_seconds,
              std::int64_t simulated);

 private:
  int fixed_;
  bool measured_ = false;
  std::optional<program::GroundingCost> cost_;
  std::optional<double> simulate_per_sample_;
};

}  // namespace ifl::ccsp
