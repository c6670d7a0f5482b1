#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ifl {
namespace {

std::vector<std::uint64_t> Draw(Rng rng, int n) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(rng.NextU64());
  return out;
}

TEST(RngTest, SameSeedSameStream) { EXPECT_EQ(Draw(Rng(42), 100), Draw(Rng(42), 100)); }

TEST(RngTest, DifferentSeedsDiffer) { EXPECT_NE(Draw(Rng(1), 10), Draw(Rng(2), 10)); }

TEST(RngTest, StreamIsPinned) {
  // The stream is part of the reproducibility contract: recorded episodes depend on it.
  Rng rng(0);
  EXPECT_EQ(rng.NextU64(), 0x99ec5f36cb75f2b4ULL);
}

TEST(RngTest, DeriveIsPathDependentAndStable) {
  EXPECT_EQ(Draw(Rng::Derive({7, 1, 3}), 5), Draw(Rng::Derive({7, 1, 3}), 5));
  EXPECT_NE(Draw(Rng::Derive({7, 1, 3}), 5), Draw(Rng::Derive({7, 3, 1}), 5));
  EXPECT_NE(Draw(Rng::Derive({7, 1}), 5), Draw(Rng::Derive({7, 1, 0}), 5));
}

TEST(RngTest, UniformStaysInRangeWithTheRightMean) {
  Rng rng(5);
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Uniform(-0.3, 0.3);
    ASSERT_GE(x, -0.3);
    ASSERT_LT(x, 0.3);
    sum += x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.003);
}

TEST(RngTest, UniformIntCoversEveryValueEvenly) {
  Rng rng(9);
  std::vector<int> counts(6, 0);
  for (int i = 0; i < 60000; ++i) counts[rng.UniformInt(6)]++;
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

TEST(RngTest, NormalHasUnitVariance) {
  Rng rng(11);
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Normal(1.0, 2.0);
    sum += x;
    sq += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(sq / n - mean * mean), 2.0, 0.02);
}

}  // namespace
}  // namespace ifl
