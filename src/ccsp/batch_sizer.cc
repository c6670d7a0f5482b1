#include "ccsp/batch_sizer.h"

#include <algorithm>
#include <cmath>

namespace ifl::ccsp {

int BatchSizer::Next(std::int64_t unclaimed, int threads) const {
  if (fixed_ > 0) return fixed_;
  if (!measured_) return 1;  // the first batch measures
  std::int64_t size = kUnmeasuredBatch;
  if (cost_) {
    const double per_sample = cost_->per_call_seconds + simulate_per_sample_.value_or(0.0);
    const double wanted = per_sample > 0.0
                              ? std::ceil(cost_->round_trip_seconds / (kOverheadShare * per_sample))
                              : static_cast<double>(kMaxBatch);
    const int cap = simulate_per_sample_ ? kMaxBatch : kUnmeasuredBatch;
    size = static_cast<std::int64_t>(std::clamp(wanted, 1.0, static_cast<double>(cap)));
  }
  // Near the end of the budget, smaller claims keep every thread busy.
  const std::int64_t share = (unclaimed + 4 * threads - 1) / (4 * std::max(1, threads));
  return static_cast<int>(std::max<std::int64_t>(1, std::min(size, share)));
}

void BatchSizer::Record(const std::optional<program::GroundingCost>& cost, double simulate_seconds,
                        std::int64_t simulated) {
  measured_ = true;
  cost_ = cost;
  if (simulated <= 0) return;
  const double per_sample = simulate_seconds / static_cast<double>(simulated);
  constexpr double kWeight = 0.2;
  simulate_per_sample_ =
      simulate_per_sample_ ? *simulate_per_sample_ + kWeight * (per_sample - *simulate_per_sample_)
                           : per_sample;
}

}  // namespace ifl::ccsp
