// The adaptive ground batch (ccsp/batch_sizer.h): a fixed size is kept; otherwise the first
// batch measures, then the batch grows with the round trip's share of a sample's cost, within
// [1, kMaxBatch], and shrinks near the end of the budget. (That results do not depend on it is
// tested with the solver: ccsp_solver_test, ccsp_drawing_test.)
#include "ccsp/batch_sizer.h"

#include <gtest/gtest.h>

namespace ifl::ccsp {
namespace {

constexpr std::int64_t kMany = 1'000'000;

program::GroundingCost Cost(double round_trip, double per_call) {
  return program::GroundingCost{round_trip, per_call};
}

TEST(BatchSizerTest, AFixedSizeIsKept) {
  BatchSizer s(5);
  EXPECT_EQ(s.Next(kMany, 1), 5);
  s.Record(Cost(1e-3, 1e-6), 1e-6, 5);
  EXPECT_EQ(s.Next(kMany, 2), 5);
}

TEST(BatchSizerTest, TheFirstAdaptiveBatchMeasures) {
  BatchSizer s(0);
  EXPECT_EQ(s.Next(kMany, 1), 1);
  // A grounder without a cost (in-process) gets the unmeasured size.
  s.Record(std::nullopt, 1e-6, 1);
  EXPECT_EQ(s.Next(kMany, 1), BatchSizer::kUnmeasuredBatch);
}

TEST(BatchSizerTest, CheapSamplesGetLargeBatchesExpensiveOnesSmallOnes) {
  // 50 us per round trip, 5 us per call, 1 us of simulation: 50 / (0.1 * 6) = 84 -> the cap.
  BatchSizer cheap(0);
  cheap.Record(Cost(50e-6, 5e-6), 1e-6, 1);
  EXPECT_EQ(cheap.Next(kMany, 1), BatchSizer::kMaxBatch);
  // 50 us per round trip, 10 us per call, 20 us of simulation: 50 / (0.1 * 30) = 16.7 -> 17.
  BatchSizer rejected(0);
  rejected.Record(Cost(50e-6, 10e-6), 20e-6, 1);
  EXPECT_EQ(rejected.Next(kMany, 1), 17);
  // A settling twin (4 ms per sample): the round trip is negligible, one sample per batch.
  BatchSizer settling(0);
  settling.Record(Cost(50e-6, 10e-6), 4e-3, 1);
  EXPECT_EQ(settling.Next(kMany, 2), 1);
}

TEST(BatchSizerTest, UntilTheSimulationIsMeasuredTheBatchIsCapped) {
  // Every call so far failed in the program (nothing simulated), or the cost came from an
  // earlier run: at most kUnmeasuredBatch.
  BatchSizer s(0, Cost(50e-6, 1e-6));
  EXPECT_EQ(s.Next(kMany, 1), BatchSizer::kUnmeasuredBatch);
  s.Record(Cost(50e-6, 1e-6), 0.0, 0);
  EXPECT_EQ(s.Next(kMany, 1), BatchSizer::kUnmeasuredBatch);
  s.Record(Cost(50e-6, 1e-6), 1e-6, 1);
  EXPECT_EQ(s.Next(kMany, 1), BatchSizer::kMaxBatch);
}

TEST(BatchSizerTest, NearTheEndClaimsShrinkSoThatEveryThreadGetsWork) {
  BatchSizer s(0);
  s.Record(Cost(50e-6, 1e-6), 1e-6, 1);
  EXPECT_EQ(s.Next(80, 2), 10);  // a quarter of each thread's share
  EXPECT_EQ(s.Next(3, 2), 1);
  EXPECT_EQ(s.Next(0, 2), 1);
  EXPECT_EQ(s.Next(-5, 2), 1);  // the claim counter can pass the budget
}

}  // namespace
}  // namespace ifl::ccsp
