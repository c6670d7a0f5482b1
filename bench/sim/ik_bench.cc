// Cost of the UR5e kinematics: one IK solve (all eight branches, limits, nearest-seed
// selection), every branch, and the forward kinematics of the tip and of all link frames.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rng.h"
#include "sim/ur5e.h"

namespace ifl::sim {
namespace {

// Reachable tip poses from random joints, cycled through so the branch predictor cannot
// learn one pose.
struct Workload {
  std::vector<Joints> joints;
  std::vector<Pose> tips;
};

const Workload& GetWorkload() {
  static const Workload w = [] {
    Workload out;
    Rng rng(7);
    for (int i = 0; i < 1024; ++i) {
      Joints q;
      for (std::size_t j = 0; j < 6; ++j) q[j] = rng.Uniform(kJointLower[j], kJointUpper[j]);
      out.joints.push_back(q);
      out.tips.push_back(ForwardKinematics(q));
    }
    return out;
  }();
  return w;
}

void BM_InverseKinematicsNearest(benchmark::State& state) {
  const Workload& w = GetWorkload();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 1023;
    benchmark::DoNotOptimize(InverseKinematics(w.tips[k], w.joints[(k + 1) & 1023]));
  }
}
BENCHMARK(BM_InverseKinematicsNearest);

void BM_InverseKinematicsAll(benchmark::State& state) {
  const Workload& w = GetWorkload();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 1023;
    benchmark::DoNotOptimize(InverseKinematicsAll(w.tips[k], w.joints[(k + 1) & 1023]));
  }
}
BENCHMARK(BM_InverseKinematicsAll);

void BM_ForwardKinematicsTip(benchmark::State& state) {
  const Workload& w = GetWorkload();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ForwardKinematics(w.joints[i++ & 1023]));
}
BENCHMARK(BM_ForwardKinematicsTip);

void BM_ForwardKinematicsFrames(benchmark::State& state) {
  const Workload& w = GetWorkload();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ForwardKinematicsFrames(w.joints[i++ & 1023]));
}
BENCHMARK(BM_ForwardKinematicsFrames);

}  // namespace
}  // namespace ifl::sim

BENCHMARK_MAIN();
