// Constraint-guided sampling (ccsp/guided_strategy.h) on the fake tabletop: interval
// constraints narrow the domain (and never exclude the passing samples they were fitted to),
// other constraints reject grounded plans before physics, CEM generations; every result is the
// same at 1, 2 and 4 threads.
#include "ccsp/guided_strategy.h"

#include <gtest/gtest.h>

#include "ccsp/ccsp_solver.h"
#include "fake_world.h"

namespace ifl::ccsp {
namespace {

namespace fake = ::ifl::ccsp::testing;
using program::ContinuousSampler;
using program::DiscreteSampler;
using program::ParameterDomain;

ParameterDomain XyDomain() {
  return {{"x", ContinuousSampler{-0.3, 0.3}}, {"y", ContinuousSampler{-0.8, -0.2}}};
}

// The fake table: one block at (0, -0.5), a place is stable only in a 8 cm × 8 cm corner.
struct Corner {
  fake::FakeTable table;
  std::shared_ptr<std::atomic<std::int64_t>> ground_calls =
      std::make_shared<std::atomic<std::int64_t>>(0);
  Corner() {
    table.blocks = {{"object_2", 0.0, -0.5, 0.02}};
    table.stable_regions = std::vector<fake::Rect>{{0.20, 0.28, -0.30, -0.22}};
  }
  CcspProblem Problem() const {
    CcspProblem p;
    p.make_simulator = [t = table] { return std::make_unique<fake::FakeTableSimulator>(t); };
    p.make_grounder = [c = ground_calls] {
      return std::make_unique<fake::FakeProgramGrounder>(
          XyDomain(),
          [](const program::ParameterVector& v, std::uint64_t) {
            return Result<Plan>(
                fake::PickPlace(0.0, -0.5, std::get<double>(v[0]), std::get<double>(v[1])));
          },
          c);
    };
    return p;
  }
};

constraints::Formula F(std::string_view text) {
  auto f = constraints::ParseFormula(text, "fixture");
  EXPECT_TRUE(f.has_value()) << (f ? "" : f.error().ToString());
  return f ? *f : constraints::Formula{};
}

CcspResult GuidedStrategySolve(const Corner& w, const CcspOptions& o) {
  auto r = SolveCcsp(w.Problem(), o);
  EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().ToString());
  return r ? *std::move(r) : CcspResult{};
}

Json GuidedStrategyDeterministic(const CcspResult& r) {
  Json j = ToJson(r);
  j.erase("timing");
  return j;
}

TEST(NarrowDomain, IntervalsNarrowDisjointOnesAreIgnored) {
  GuidanceOptions g;
  g.constraints = {F("x ∈ [0.2, 0.28] ∧ y > -0.3"), F("x < -0.5"), F("Clearance(?a, ?b) > 0")};
  const GuidedDomain d = NarrowDomain(XyDomain(), g);
  const auto& x = std::get<ContinuousSampler>(d.domain[0].sampler);
  const auto& y = std::get<ContinuousSampler>(d.domain[1].sampler);
  EXPECT_DOUBLE_EQ(x.min, 0.2);
  EXPECT_DOUBLE_EQ(x.max, 0.28);
  EXPECT_DOUBLE_EQ(y.min, -0.3);
  EXPECT_DOUBLE_EQ(y.max, -0.2);  // the program's own upper end
  ASSERT_EQ(d.narrowed.size(), 2u);
  EXPECT_NE(d.narrowed[0].constraint.find("fixture:1:1"), std::string::npos);
  ASSERT_EQ(d.ignored.size(), 1u);
  EXPECT_NE(d.ignored[0].find("disjoint"), std::string::npos) << d.ignored[0];
  // The non-interval atom is left for the pre-physics check.
  ASSERT_EQ(d.checks.size(), 1u);
  EXPECT_EQ(d.checks[0].body.atoms.size(), 1u);
}

TEST(NarrowDomain, NeverExcludesThePassingSamplesItWasFittedTo) {
  GuidanceOptions g;
  g.constraints = {F("x ∈ [0.2, 0.28]"), F("mode = 2")};
  g.keep = {{0.15, -0.25, 1.0}, {0.29, -0.21, 3.0}};  // passing samples outside the intervals
  ParameterDomain domain = XyDomain();
  domain.push_back({"mode", DiscreteSampler{{1.0, 2.0, 3.0, 4.0}}});
  const GuidedDomain d = NarrowDomain(domain, g);
  const auto& x = std::get<ContinuousSampler>(d.domain[0].sampler);
  for (const auto& v : g.keep) {
    EXPECT_GE(std::get<double>(v[0]), x.min);
    EXPECT_LE(std::get<double>(v[0]), x.max);
  }
  const auto& mode = std::get<DiscreteSampler>(d.domain[2].sampler);
  EXPECT_EQ(mode.values, (std::vector<ActionParam>{1.0, 2.0, 3.0}));
  // keep vectors of another domain (other names) are not used
  g.keep_names = {"a", "b", "c"};
  const GuidedDomain other = NarrowDomain(domain, g);
  EXPECT_DOUBLE_EQ(std::get<ContinuousSampler>(other.domain[0].sampler).min, 0.2);
}

TEST(GuidedSampling, NarrowedDomainFindsTheCornerWithFewerSamples) {
  const Corner w;
  CcspOptions o;
  o.budget = 2000;
  o.episode_seed = 5;
  const CcspResult rejection = GuidedStrategySolve(w, o);
  ASSERT_TRUE(rejection.feasible);
  o.strategy = StrategyKind::kGuided;
  o.guidance.constraints = {F("x ∈ [0.2, 0.28] ∧ y ∈ [-0.3, -0.22]")};
  const CcspResult guided = GuidedStrategySolve(w, o);
  ASSERT_TRUE(guided.feasible);
  EXPECT_EQ(guided.strategy, "guided");
  EXPECT_LT(guided.samples_used * 5, rejection.samples_used)
      << guided.samples_used << " vs " << rejection.samples_used;
  const Json j = ToJson(guided);
  ASSERT_TRUE(j.contains("guidance"));
  EXPECT_EQ(j["guidance"]["narrowed"].size(), 2u);
}

TEST(GuidedSampling, PrePhysicsChecksRedrawAndAreIdenticalAtAnyThreadCount) {
  const Corner w;
  CcspOptions o;
  o.budget = 300;
  o.episode_seed = 9;
  o.stop_at_first_feasible = false;
  o.keep_samples = true;
  o.strategy = StrategyKind::kGuided;
  o.guidance.constraints = {F("x + y > -0.2")};  // not an interval: checked on each draw
  o.guidance.max_redraws = 64;
  const CcspResult r = GuidedStrategySolve(w, o);
  EXPECT_GT(r.redraws, 0);
  ASSERT_EQ(r.samples.size(), 300u);
  for (const SampleOutcome& s : r.samples) {
    EXPECT_GT(std::get<double>(s.values[0]) + std::get<double>(s.values[1]), -0.2);
  }
  const Json reference = GuidedStrategyDeterministic(r);
  for (const int threads : {1, 2, 4}) {
    o.threads = threads;
    o.ground_batch = threads == 4 ? 3 : 1;
    EXPECT_EQ(GuidedStrategyDeterministic(GuidedStrategySolve(w, o)), reference)
        << threads << " threads";
  }
}

TEST(CemSampling, FindsTheCornerAndIsIdenticalAtAnyThreadCount) {
  const Corner w;
  CcspOptions o;
  o.budget = 2000;
  o.episode_seed = 3;
  o.strategy = StrategyKind::kCem;
  o.guidance.cem_generation = 50;
  o.guidance.constraints = {F("x ≥ 0.1")};
  const CcspResult r = GuidedStrategySolve(w, o);
  ASSERT_TRUE(r.feasible);
  EXPECT_EQ(r.strategy, "cem");
  EXPECT_GE(r.generations, 1);
  EXPECT_EQ(r.samples_used, *r.solution_index + 1);
  EXPECT_GE(std::get<double>(r.values[0]), 0.1);
  const Json reference = GuidedStrategyDeterministic(r);
  for (const int threads : {2, 4}) {
    o.threads = threads;
    EXPECT_EQ(GuidedStrategyDeterministic(GuidedStrategySolve(w, o)), reference)
        << threads << " threads";
  }
}

TEST(Sampler, NamesParseAndUnknownOnesAreErrors) {
  EXPECT_EQ(*ParseSampler("guided"), StrategyKind::kGuided);
  EXPECT_EQ(*ParseSampler("cem"), StrategyKind::kCem);
  EXPECT_EQ(SamplerName(StrategyKind::kRejection), "rejection");
  auto bad = ParseSampler("uniform");
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message.find("rejection, guided, cem"), std::string::npos);
}

}  // namespace
}  // namespace ifl::ccsp
