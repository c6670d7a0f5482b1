#include "ccsp/ccsp_solver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ccsp/parameter_sampling.h"
#include "core/rng.h"
#include "fake_world.h"

namespace ifl::ccsp {
namespace {

namespace fake = ::ifl::ccsp::testing;
using program::ContinuousSampler;
using program::ParameterDomain;

using Counter = std::shared_ptr<std::atomic<std::int64_t>>;

ParameterDomain PlaceDomain() {
  return {{"x", ContinuousSampler{-0.3, 0.3}}, {"y", ContinuousSampler{-0.8, -0.2}}};
}

// pick the block at (0, -0.5), place it at (x, y)
Result<Plan> PlaceAtXy(const program::ParameterVector& p, std::uint64_t) {
  return fake::PickPlace(0.0, -0.5, std::get<double>(p[0]), std::get<double>(p[1]));
}

fake::FakeTable Table(std::optional<std::vector<fake::Rect>> regions, bool obstacles = true) {
  fake::FakeTable t;
  t.blocks = {{"object_2", 0.0, -0.5, 0.02}};
  if (obstacles) {
    t.obstacles = {{"object_5", 0.15, -0.4, 0.08}, {"object_6", -0.15, -0.6, 0.08}};
  }
  t.stable_regions = std::move(regions);
  return t;
}

struct World {
  fake::FakeTable table;
  ParameterDomain domain = PlaceDomain();
  fake::FakeProgramGrounder::Program program = PlaceAtXy;
  Counter ground_calls = std::make_shared<std::atomic<std::int64_t>>(0);
  Counter resets = std::make_shared<std::atomic<std::int64_t>>(0);

  CcspProblem Problem() const {
    CcspProblem p;
    p.make_simulator = [t = table, r = resets] {
      return std::make_unique<fake::FakeTableSimulator>(t, r);
    };
    p.make_grounder = [d = domain, f = program, c = ground_calls] {
      return std::make_unique<fake::FakeProgramGrounder>(d, f, c);
    };
    return p;
  }
};

const std::vector<fake::Rect> kCornerRegion{{0.20, 0.28, -0.30, -0.22}};

Json Deterministic(const CcspResult& r) {
  Json j = ToJson(r);
  j.erase("timing");
  return j;
}

CcspResult Solve(const World& w, CcspOptions o) {
  Result<CcspResult> r = SolveCcsp(w.Problem(), o);
  EXPECT_TRUE(r) << r.error().ToString();
  return r ? *std::move(r) : CcspResult{};
}

TEST(CcspSolverTest, ThreadCountDoesNotChangeTheResult) {
  for (const bool region : {true, false}) {
    for (const bool stop : {true, false}) {
      World w{Table(region ? std::optional(kCornerRegion)
                           : std::optional<std::vector<fake::Rect>>(std::vector<fake::Rect>{}))};
      CcspOptions o;
      o.budget = 400;
      o.episode_seed = 17;
      o.stop_at_first_feasible = stop;
      o.ground_batch = 1;
      const Json reference = Deterministic(Solve(w, o));
      EXPECT_EQ(reference["feasible"].get<bool>(), region);
      for (const int threads : {1, 2, 4}) {
        for (const int batch : {0, 1, 3}) {
          o.threads = threads;
          o.ground_batch = batch;
          const CcspResult r = Solve(w, o);
          EXPECT_EQ(Deterministic(r), reference)
              << "threads " << threads << " batch " << batch << " region " << region;
          EXPECT_EQ(r.timing.threads, threads);
        }
      }
    }
  }
}

TEST(CcspSolverTest, BudgetIsRespectedOnFailure) {
  World w{Table(std::vector<fake::Rect>{})};
  CcspOptions o;
  o.budget = 137;
  o.threads = 4;
  o.ground_batch = 5;
  const CcspResult r = Solve(w, o);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(w.ground_calls->load(), 137);
  EXPECT_EQ(w.resets->load(), 137);
  EXPECT_EQ(r.samples_used, 137);
  EXPECT_EQ(r.statistics.samples, 137);
  EXPECT_EQ(r.statistics.violating, 137);
  std::int64_t histogram_total = 0;
  for (const auto& [step, n] : r.statistics.failing_step_histogram) histogram_total += n;
  EXPECT_EQ(histogram_total, 137);
}

TEST(CcspSolverTest, BudgetIsRespectedOnSuccess) {
  World w{Table(kCornerRegion)};
  CcspOptions o;
  o.budget = 1000;
  o.threads = 4;
  o.ground_batch = 8;
  const CcspResult r = Solve(w, o);
  ASSERT_TRUE(r.feasible);
  EXPECT_GE(w.ground_calls->load(), r.samples_used);
  EXPECT_LE(w.ground_calls->load(), 1000);
  EXPECT_LE(r.timing.samples_evaluated, w.ground_calls->load());
}

TEST(CcspSolverTest, FeedbackTextHasThePapersFormat) {
  // both obstacles sit on the block: every pick touches both of them
  World w{Table(std::nullopt)};
  w.table.obstacles = {{"object_6", 0.0, -0.5, 0.05}, {"object_5", 0.0, -0.49, 0.05}};
  w.program = [](const program::ParameterVector&, std::uint64_t) {
    return Result<Plan>(fake::PickPlace(0.0, -0.5, 0.1, -0.4));
  };
  CcspOptions o;
  o.budget = 250;
  o.threads = 2;
  const CcspResult r = Solve(w, o);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.Feedback(),
            "250 occurrences: Step 0, Action pick, Violation: [Twin] Collision detected between "
            "object_5 object gripper finger\n"
            "250 occurrences: Step 0, Action pick, Violation: [Twin] Collision detected between "
            "object_6 object gripper finger\n");
  ASSERT_EQ(r.statistics.constraints.size(), 2u);
  EXPECT_EQ(r.statistics.by_kind.at("collision"), 250);
  EXPECT_EQ(r.statistics.failing_step_histogram.at(0), 250);
}

TEST(CcspSolverTest, SameCollisionAtDifferentStepsIsOneConstraint) {
  // place at a random point, then pick it up again and place at a fixed spot on object_5
  World w{Table(std::nullopt, false)};
  w.table.blocks = {{"object_2", 0.0, -0.5, 0.5}};  // any pick succeeds
  w.table.obstacles = {{"object_5", 0.25, -0.25, 0.05}};
  w.program = [](const program::ParameterVector& p, std::uint64_t) {
    Plan plan = fake::PickPlace(0.0, -0.5, std::get<double>(p[0]), std::get<double>(p[1]));
    plan.push_back(Action{"pick", {std::get<double>(p[0]), std::get<double>(p[1])}});
    plan.push_back(Action{"place", {0.25, -0.25}});
    return Result<Plan>(plan);
  };
  CcspOptions o;
  o.budget = 300;
  const CcspResult r = Solve(w, o);
  EXPECT_FALSE(r.feasible);
  // modes are keyed by step (protocol), constraints are not
  std::int64_t step1 = 0, step3 = 0;
  for (const ViolationMode& m : r.modes) {
    if (m.step == 1) step1 += m.count;
    if (m.step == 3) step3 += m.count;
  }
  EXPECT_GT(step1, 0);
  EXPECT_GT(step3, 0);
  ASSERT_FALSE(r.statistics.constraints.empty());
  const ConstraintCount& c = r.statistics.constraints[0];
  EXPECT_EQ(c.action, "place");
  EXPECT_EQ(c.count, step1 + step3);
  EXPECT_EQ(c.by_step.at(1), step1);
  EXPECT_EQ(c.by_step.at(3), step3);
}

TEST(CcspSolverTest, NarrowRegionIsFoundWhenItExists) {
  const fake::Rect narrow{0.100, 0.115, -0.515, -0.500};  // 1/1600 of the table
  World w{Table(std::vector<fake::Rect>{narrow}, false)};
  CcspOptions o;
  o.budget = kDrawingBudget;
  o.threads = 2;
  o.episode_seed = 5;
  const CcspResult r = Solve(w, o);
  ASSERT_TRUE(r.feasible);
  ASSERT_EQ(r.plan.size(), 2u);
  const double x = std::get<double>(r.plan[1].params[0]);
  const double y = std::get<double>(r.plan[1].params[1]);
  EXPECT_TRUE(narrow.Contains(x, y));
  EXPECT_EQ(std::get<double>(r.values[0]), x);
  EXPECT_EQ(std::get<double>(r.values[1]), y);
  EXPECT_EQ(r.samples_used, *r.solution_index + 1);
  EXPECT_EQ(r.statistics.feasible, 1);
  EXPECT_EQ(r.statistics.violating, r.samples_used - 1);
  EXPECT_EQ(r.Feedback(), "");
}

TEST(CcspSolverTest, NarrowRegionAbsentIsReportedAsFailure) {
  World w{Table(std::vector<fake::Rect>{}, false)};
  CcspOptions o;
  o.budget = kDrawingBudget;
  o.threads = 2;
  o.episode_seed = 5;
  const CcspResult r = Solve(w, o);
  EXPECT_FALSE(r.feasible);
  EXPECT_FALSE(r.solution_index);
  EXPECT_TRUE(r.plan.empty());
  EXPECT_EQ(r.samples_used, kDrawingBudget);
  ASSERT_EQ(r.modes.size(), 1u);
  EXPECT_EQ(r.modes[0].Text(),
            "Step 1, Action place, Violation: [Twin] Unstable placement of object_2");
  EXPECT_EQ(r.Feedback(),
            "10000 occurrences: Step 1, Action place, Violation: [Twin] Unstable "
            "placement of object_2\n");
}

TEST(CcspSolverTest, GroundErrorsAreCountedAsAModeWithoutAborting) {
  for (const bool region : {false, true}) {
    World w{Table(region ? std::optional(std::vector<fake::Rect>{{-0.3, 0.2, -0.8, -0.2}})
                         : std::optional(std::vector<fake::Rect>{}),
                  false)};
    auto errors = std::make_shared<std::atomic<std::int64_t>>(0);
    w.program = [errors](const program::ParameterVector& p, std::uint64_t s) -> Result<Plan> {
      if (std::get<double>(p[0]) > 0.2) {
        errors->fetch_add(1);
        return MakeError(ErrorCode::kSandbox,
                         "Traceback (most recent call last):\n  File \"<llm>\", line 7, in "
                         "gen_plan\n    ratio = 1 / 0\nZeroDivisionError: division by zero\n");
      }
      return PlaceAtXy(p, s);
    };
    CcspOptions o;
    o.budget = 300;
    o.threads = region ? 1 : 2;  // one thread on success, so no sample beyond the answer runs
    o.stop_at_first_feasible = !region;
    const CcspResult r = Solve(w, o);
    EXPECT_EQ(r.feasible, region);
    EXPECT_EQ(r.samples_used, 300);
    EXPECT_EQ(r.statistics.program_errors, errors->load());
    EXPECT_GT(errors->load(), 0);
    const auto it = std::find_if(r.modes.begin(), r.modes.end(), [](const ViolationMode& m) {
      return m.kind == ModeKind::kProgramError;
    });
    ASSERT_NE(it, r.modes.end());
    EXPECT_EQ(it->Text(), "Program error: ZeroDivisionError: division by zero");
    EXPECT_EQ(it->count, errors->load());
    EXPECT_NE(it->detail.find("ratio = 1 / 0"), std::string::npos);
    if (!region) {
      EXPECT_EQ(r.statistics.program_errors + r.statistics.violating, 300);
      EXPECT_NE(r.Feedback().find("First occurrence (sample"), std::string::npos);
    }
  }
}

TEST(CcspSolverTest, AnswerIsTheLowestFeasibleIndex) {
  // "Lowest" is checked without the solver's own draw: the answer's values lie in the stable
  // region, and a run whose budget stops just before the answer finds nothing (every earlier
  // sample fails), at 4 threads and at 1.
  const fake::Rect region{0.0, 0.3, -0.3, -0.2};
  World w{Table(std::vector<fake::Rect>{region}, false)};
  int rounds_with_earlier_failures = 0;
  for (const std::uint64_t round : {0u, 1u, 2u}) {
    CcspOptions o;
    o.budget = 1000;
    o.threads = 4;
    o.episode_seed = 99;
    o.round = round;
    const CcspResult r = Solve(w, o);
    ASSERT_TRUE(r.feasible);
    const std::int64_t k = *r.solution_index;
    ASSERT_EQ(r.values.size(), 2u);
    EXPECT_TRUE(region.Contains(std::get<double>(r.values[0]), std::get<double>(r.values[1])));
    EXPECT_EQ(r.samples_used, k + 1);
    EXPECT_EQ(r.statistics.samples, k + 1);
    EXPECT_EQ(r.statistics.violating, k);
    if (k > 0) {
      ++rounds_with_earlier_failures;
      CcspOptions before = o;
      before.budget = k;
      const CcspResult b = Solve(w, before);
      EXPECT_FALSE(b.feasible) << "a sample before " << k << " is feasible";
      EXPECT_EQ(b.statistics.violating, k);
    }
    CcspOptions one = o;
    one.threads = 1;
    EXPECT_EQ(Solve(w, one).solution_index, r.solution_index);
    // The answer's values are the draw of its own per-sample stream, as documented:
    // Derive({seed, round, i}), the call seed, then the values.
    Rng rng = Rng::Derive({99, round, static_cast<std::uint64_t>(k)});
    rng.NextU64();
    const program::ParameterVector v = DrawParameters(w.domain, rng);
    EXPECT_EQ(std::get<double>(v[0]), std::get<double>(r.values[0]));
    EXPECT_EQ(std::get<double>(v[1]), std::get<double>(r.values[1]));
  }
  // The region holds 1/12 of the domain: some round must have failed samples before its
  // answer, or the "before" check above never ran.
  EXPECT_GT(rounds_with_earlier_failures, 0);
}

TEST(CcspSolverTest, ParameterSummariesSeparatePassingFromFailing) {
  // stable only for x >= 0: passing samples have x >= 0, failing ones x < 0
  World w{Table(std::vector<fake::Rect>{{0.0, 0.3, -0.8, -0.2}}, false)};
  CcspOptions o;
  o.budget = 500;
  o.stop_at_first_feasible = false;
  const CcspResult r = Solve(w, o);
  ASSERT_TRUE(r.feasible);
  ASSERT_EQ(r.statistics.parameters.size(), 2u);
  const ParameterSummary& x = r.statistics.parameters[0];
  EXPECT_EQ(x.name, "x");
  ASSERT_TRUE(x.passing.numeric && x.failing.numeric);
  EXPECT_EQ(x.passing.count + x.failing.count, 500);
  EXPECT_EQ(x.passing.count, r.statistics.feasible);
  EXPECT_GE(x.passing.numeric->min, 0.0);
  EXPECT_LT(x.failing.numeric->max, 0.0);
  EXPECT_LE(x.failing.numeric->q10, x.failing.numeric->q50);
  EXPECT_LE(x.failing.numeric->q50, x.failing.numeric->q90);
  ASSERT_EQ(x.by_mode.size(), 1u);
  EXPECT_EQ(x.by_mode[0].second.count, r.modes[0].count);
}

TEST(CcspSolverTest, CategoricalAndPoseParametersAreSummarised) {
  World w{Table(std::vector<fake::Rect>{}, false)};
  w.domain = {{"obj", program::DiscreteSampler{{std::string("object_2"), std::string("object_3")}}},
              {"grasp", program::GraspSampler{}}};
  w.program = [](const program::ParameterVector&, std::uint64_t) {
    return Result<Plan>(fake::PickPlace(0.0, -0.5, 0.0, -0.4));
  };
  CcspOptions o;
  o.budget = 200;
  const CcspResult r = Solve(w, o);
  ASSERT_EQ(r.statistics.parameters.size(), 5u);  // obj, grasp.x, grasp.y, grasp.z, grasp.yaw
  const ParameterSummary& obj = r.statistics.parameters[0];
  EXPECT_FALSE(obj.numeric);
  EXPECT_EQ(obj.failing.categories.at("object_2") + obj.failing.categories.at("object_3"), 200);
  const ParameterSummary& gz = r.statistics.parameters[3];
  EXPECT_EQ(gz.name, "grasp.z");
  ASSERT_TRUE(gz.failing.numeric);
  EXPECT_NEAR(gz.failing.numeric->mean, 0.005, 1e-12);
}

TEST(CcspSolverTest, EmptyPlansAreAFailureMode) {
  World w{Table(std::nullopt)};
  w.program = [](const program::ParameterVector&, std::uint64_t) { return Result<Plan>(Plan{}); };
  CcspOptions o;
  o.budget = 20;
  CcspResult r = Solve(w, o);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.statistics.empty_plans, 20);
  EXPECT_EQ(r.Feedback(), "20 occurrences: Program error: gen_plan returned an empty plan\n");
  o.reject_empty_plans = false;
  r = Solve(w, o);
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(*r.solution_index, 0);
}

TEST(CcspSolverTest, BadInputsAreErrors) {
  World w{Table(std::nullopt)};
  w.domain = {{"obj", program::DiscreteSampler{}}};
  Result<CcspResult> r = SolveCcsp(w.Problem(), {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "gen_domain[obj]");
  CcspOptions o;
  o.budget = 0;
  EXPECT_FALSE(SolveCcsp(World{Table(std::nullopt)}.Problem(), o));
  o.budget = 10;
  o.strategy = StrategyKind::kGaussian;
  EXPECT_FALSE(SolveCcsp(World{Table(std::nullopt)}.Problem(), o));  // no base plan
  CcspProblem gaussian = World{Table(std::nullopt)}.Problem();
  gaussian.base_plan = fake::PickPlace(0, -0.5, 0.1, -0.4);
  EXPECT_TRUE(SolveCcsp(gaussian, o));
  o.gaussian.length_scale = -1.0;
  EXPECT_FALSE(SolveCcsp(gaussian, o));
  CcspProblem no_sim = World{Table(std::nullopt)}.Problem();
  no_sim.make_simulator = nullptr;
  EXPECT_FALSE(SolveCcsp(no_sim, {}));
}

TEST(CcspSolverTest, ProgressIsMonotonicAndEndsWithTheCountedSamples) {
  World w{Table(std::vector<fake::Rect>{})};
  std::vector<CcspProgress> calls;
  CcspOptions o;
  o.budget = 300;
  o.threads = 2;
  o.progress_every = 10;
  o.on_progress = [&calls](const CcspProgress& p) { calls.push_back(p); };
  const CcspResult r = Solve(w, o);
  ASSERT_GE(calls.size(), 2u);
  for (std::size_t i = 1; i < calls.size(); ++i) {
    EXPECT_GE(calls[i].completed, calls[i - 1].completed);
  }
  for (std::size_t i = 0; i + 1 < calls.size(); ++i) EXPECT_FALSE(calls[i].finished);
  EXPECT_TRUE(calls.back().finished);
  EXPECT_EQ(calls.back().completed, r.samples_used);
  EXPECT_EQ(calls.back().budget, 300);
}

TEST(CcspSolverTest, JsonCarriesTheEpisodeRecord) {
  World w{Table(kCornerRegion)};
  CcspOptions o;
  o.budget = 500;
  o.episode_seed = 3;
  const CcspResult r = Solve(w, o);
  ASSERT_TRUE(r.feasible);
  const Json j = ToJson(r);
  EXPECT_EQ(j["strategy"], "rejection");
  EXPECT_EQ(j["solution_index"].get<std::int64_t>(), *r.solution_index);
  EXPECT_EQ(j["plan"], ToJson(r.plan));
  EXPECT_EQ(j["values"].size(), 2u);
  EXPECT_EQ(j["statistics"]["samples"].get<std::int64_t>(), r.samples_used);
  EXPECT_EQ(j["modes"].size(), r.modes.size());
  EXPECT_TRUE(j["timing"].contains("ground_seconds"));
  EXPECT_TRUE(j["timing"].contains("simulate_seconds"));
  EXPECT_EQ(j["statistics"]["parameters"][0]["name"], "x");
  // a JSON round trip of the plan gives the same plan back
  Result<Plan> back = PlanFromJson(j["plan"], "result");
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, r.plan);
}

}  // namespace
}  // namespace ifl::ccsp

// ---- GraspSampler(object): draws from the simulator's grasp source ---------------------------
namespace ifl::ccsp {
namespace {

// Every step is feasible except "bump" (a collision); grasps of "stuck" cannot be drawn. The
// source burns `burn` numbers of its stream per draw, like a sampler that rejects draws.
class GraspWorld final : public sim::PlanSimulator, public sim::GraspSource {
 public:
  explicit GraspWorld(int burn = 1) : burn_(burn) {}
  void Reset() override {}
  std::vector<Violation> Step(const Action& a, int) override {
    if (a.name == "bump") return {Violation{ViolationKind::kCollision, "[Twin] bump", {}, {}}};
    return {};
  }
  sim::GraspSource* grasp_source() override { return this; }
  Result<Pose> SampleGrasp(const std::string& object, Rng& rng) override {
    for (int i = 1; i < burn_; ++i) rng.NextU64();
    if (object == "stuck") {
      return MakeError(ErrorCode::kNotFound, "no holding top-down grasp of stuck in 400 draws");
    }
    return Pose::FromXyzRpy(rng.Uniform(-0.01, 0.01), 0.0, 0.005, 0.0, 3.14, 0.0);
  }

 private:
  int burn_;
};

CcspResult SolveGrasp(ParameterDomain domain, fake::FakeProgramGrounder::Program program,
                      CcspOptions o, int burn = 1) {
  CcspProblem p;
  p.make_simulator = [burn] { return std::make_unique<GraspWorld>(burn); };
  p.make_grounder = [d = std::move(domain), f = std::move(program)] {
    return std::make_unique<fake::FakeProgramGrounder>(d, f);
  };
  Result<CcspResult> r = SolveCcsp(p, o);
  EXPECT_TRUE(r) << r.error().ToString();
  return r ? *std::move(r) : CcspResult{};
}

TEST(CcspGraspTest, AGraspThatCannotBeDrawnFailsTheStepThatUsesIt) {
  const ParameterDomain domain{{"g", program::GraspSampler{"stuck"}},
                               {"x", ContinuousSampler{0, 1}}};
  auto program = [](const program::ParameterVector& p, std::uint64_t) {
    return Result<Plan>(Plan{Action{"move", {std::get<double>(p[1])}},
                             Action{"pick", {std::string("stuck"), p[0]}}});
  };
  CcspOptions o;
  o.budget = 10;
  const CcspResult r = SolveGrasp(domain, program, o);
  EXPECT_FALSE(r.feasible);
  ASSERT_EQ(r.modes.size(), 1u);
  EXPECT_EQ(r.modes[0].Text(), "Step 1, Action pick, Violation: Infeasible grasp");
  EXPECT_EQ(r.modes[0].count, 10);
  EXPECT_EQ(r.modes[0].violation_kind, ViolationKind::kInfeasibleGrasp);
}

TEST(CcspGraspTest, AnEarlierViolationIsReportedFirstAndAnUnusedGraspIsHarmless) {
  const ParameterDomain domain{{"g", program::GraspSampler{"stuck"}}};
  CcspOptions o;
  o.budget = 4;
  const CcspResult bumped = SolveGrasp(
      domain,
      [](const program::ParameterVector& p, std::uint64_t) {
        return Result<Plan>(Plan{Action{"bump", {}}, Action{"pick", {std::string("stuck"), p[0]}}});
      },
      o);
  ASSERT_EQ(bumped.modes.size(), 1u);
  EXPECT_EQ(bumped.modes[0].Text(), "Step 0, Action bump, Violation: [Twin] bump");
  // The program computes its own grasp instead: the failed draw is not used, the plan runs.
  const CcspResult own = SolveGrasp(
      domain,
      [](const program::ParameterVector&, std::uint64_t) {
        return Result<Plan>(Plan{Action{"pick", {std::string("stuck"), Pose::Identity()}}});
      },
      o);
  EXPECT_TRUE(own.feasible);
}

TEST(CcspGraspTest, OtherParametersDoNotDependOnHowManyTriesAGraspTook) {
  const ParameterDomain domain{{"g", program::GraspSampler{"apple"}},
                               {"x", ContinuousSampler{0, 1}}};
  auto program = [](const program::ParameterVector& p, std::uint64_t) {
    return Result<Plan>(Plan{Action{"move", {std::get<double>(p[1])}}});
  };
  CcspOptions o;
  o.budget = 8;
  o.stop_at_first_feasible = false;
  const CcspResult cheap = SolveGrasp(domain, program, o, 1);
  const CcspResult costly = SolveGrasp(domain, program, o, 37);
  const auto xs = [](const CcspResult& r) {
    const Json j = ToJson(r);
    return j["statistics"]["parameters"][4];  // g.x, g.y, g.z, g.yaw, x
  };
  EXPECT_EQ(xs(cheap)["name"], "x");
  EXPECT_EQ(xs(cheap), xs(costly));
  EXPECT_NE(ToJson(cheap)["statistics"]["parameters"][0],
            ToJson(costly)["statistics"]["parameters"][0]);
}

TEST(CcspGraspTest, GraspSamplerOfAnObjectNeedsAGraspSource) {
  World w{Table(std::nullopt)};
  w.domain = {{"g", program::GraspSampler{"object_2"}}};
  Result<CcspResult> r = SolveCcsp(w.Problem(), CcspOptions{});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().ToString().find("has no grasp sampler"), std::string::npos);
}

}  // namespace
}  // namespace ifl::ccsp
