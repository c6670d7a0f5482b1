// Seeded random numbers. Every random draw in the project comes from an Rng passed in by the
// caller; the same seed yields the same stream on every platform and at any thread count.
//
// The generator is xoshiro256** seeded through SplitMix64. The conversions to doubles and the
// normal distribution are written out here (std:: distributions differ between standard
// libraries), so streams are reproducible bit for bit.
#pragma once

#include <cstdint>
#include <initializer_list>

namespace ifl {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  // A generator for a sub-stream identified by `path` (for example {episode_seed, round,
  // sample_index}). Independent of how many numbers were drawn from any other stream.
  static Rng Derive(std::initializer_list<std::uint64_t> path);

  std::uint64_t NextU64();
  // Uniform in [0, 1) with 53 random bits.
  double Uniform();
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi);
  // Uniform integer in [0, n); n must be positive.
  std::uint64_t UniformInt(std::uint64_t n);
  // Standard normal (Box-Muller; the second value of each pair is cached).
  double Normal();
  double Normal(double mean, double stddev) { return mean + stddev * Normal(); }

 private:
  std::uint64_t s_[4];
  double cached_normal_ = 0.0;
  bool has_cached_normal_ = false;
};

// A 64-bit mix of two values (SplitMix64 finaliser), for deriving seeds.
std::uint64_t MixSeed(std::uint64_t a, std::uint64_t b);

}  // namespace ifl
