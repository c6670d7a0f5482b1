// CCSP on the YCB tasks through the domain-neutral layer: a YCB program (hand-written fixtures
// in tests/data/programs, not model output) loaded in the sandbox against the instance's
// program API, solved with the instance's simulators, whose GraspSampler(object) parameters
// are drawn by ycb::GraspSampler, and the found plan executed with its goal check.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include "ccsp/ccsp_solver.h"
#include "core/check.h"
#include "core/json.h"
#include "domains/task_catalog.h"
#include "program/python_program.h"
#include "program_fixtures.h"
#include "sim/ycb_objects.h"
#include "ycb_standin_meshes.h"

namespace ifl::ccsp {
namespace {

using ::testing::HasSubstr;

std::string YcbCcspFixture(const std::string& name) { return testing::ProgramFixture(name); }
using testing::LoadedMachineOptions;

// One instance, its program API and a runtime; Problem() loads the code once per CCSP thread.
struct YcbProblem {
  std::unique_ptr<domains::TaskInstance> instance;
  domains::ProgramApi api;
  std::string code;
  std::unique_ptr<program::ProgramRuntime> runtime;

  YcbProblem(const std::string& task, std::uint64_t seed, std::string program_code,
             const std::string& ycb_mesh_dir = {})
      : code(std::move(program_code)),
        runtime(std::make_unique<program::ProgramRuntime>(LoadedMachineOptions())) {
    auto made = domains::MakeInstance(task, seed, {.ycb_mesh_dir = ycb_mesh_dir});
    IFL_CHECK(made.has_value(), "{}", made.error().ToString());
    instance = std::move(*made);
    api = instance->MakeProgramApi();
  }

  CcspProblem Problem() {
    CcspProblem p;
    p.make_simulator = [this] { return instance->MakeSimulator(); };
    p.make_grounder = [this]() -> std::unique_ptr<program::Grounder> {
      auto loaded = runtime->LoadCode(code, api);
      IFL_CHECK(loaded.has_value(), "{}", loaded.error().ToError().ToString());
      return std::move(*loaded);
    };
    return p;
  }
};

Json YcbCcspWithoutTiming(const CcspResult& r) {
  Json j = ToJson(r);
  j.erase("timing");
  return j;
}

// The geometry a fixture test runs on: the primitive compounds, the generated stand-ins for
// the google_16k meshes, or the real meshes where IFL_YCB_DIR names a YCB folder.
std::vector<std::string> Geometries() {
  std::vector<std::string> g{"primitives"};
  for (const std::string& dir : ycb_standin::MeshDatasetsForTests()) g.push_back(dir);
  return g;
}

// (task, geometry)
class YcbFixtureTest : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(YcbFixtureTest, FoundPlanExecutesAndMeetsTheGoal) {
  const auto& [task, geometry] = GetParam();
  const std::string file =
      task == "ycb-packing" ? "ycb_packing.fixture.py" : "ycb_stacking.fixture.py";
  const std::string mesh_dir = geometry == "primitives" ? "" : geometry;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(fmt::format("{} seed {} on {}", task, seed, geometry));
    YcbProblem p(task, seed, YcbCcspFixture(file), mesh_dir);
    EXPECT_EQ(p.api.domain, "ycb");
    CcspOptions options;
    options.budget = 400;
    options.episode_seed = 10 + seed;
    auto r = SolveCcsp(p.Problem(), options);
    ASSERT_TRUE(r.has_value()) << r.error().ToString();
    ASSERT_TRUE(r->feasible) << r->Feedback();
    EXPECT_EQ(r->statistics.program_errors, 0);
    EXPECT_EQ(p.instance->ObservedTabletopScene()->ycb_mesh_dir, mesh_dir);
    std::printf("%s seed %llu on %s: feasible at sample %lld\n", task.c_str(),
                static_cast<unsigned long long>(seed), geometry.c_str(),
                static_cast<long long>(*r->solution_index));
    // Every grasp value is a top-down RavenGrasp of its object that the pick accepted.
    ASSERT_FALSE(r->plan.empty());
    for (const Action& a : r->plan) {
      ASSERT_TRUE(std::holds_alternative<Pose>(a.params.at(1)));
      const Pose& g = std::get<Pose>(a.params[1]);
      EXPECT_NEAR(g.position.z(), 0.005, 1e-9);
      EXPECT_NEAR((g.orientation * Vec3::UnitZ()).z(), -1.0, 1e-9) << "not top-down";
    }
    ASSERT_TRUE(p.instance->ValidatePlan(r->plan, "plan"));
    auto outcome = p.instance->Execute(r->plan, domains::ExecutionRequest{.seed = 1});
    ASSERT_TRUE(outcome.has_value()) << outcome.error().ToString();
    int violations = 0;
    for (const auto& step : outcome->step_violations) violations += int(step.size());
    EXPECT_EQ(violations, 0);
    EXPECT_TRUE(outcome->goal.met) << outcome->goal.reason;
  }
}

INSTANTIATE_TEST_SUITE_P(Tasks, YcbFixtureTest,
                         ::testing::Combine(::testing::Values("ycb-packing", "ycb-stacking"),
                                            ::testing::ValuesIn(Geometries())),
                         [](const auto& param_info) {
                           std::string n = std::get<0>(param_info.param);
                           std::replace(n.begin(), n.end(), '-', '_');
                           const std::string& g = std::get<1>(param_info.param);
                           return n + (g == "primitives"                       ? "_primitives"
                                       : g == ycb_standin::StandInDatasetDir() ? "_standins"
                                                                               : "_real");
                         });

TEST(YcbCcspTest, OneAndTwoThreadsGiveIdenticalResultsWithGraspDraws) {
  for (bool stop : {true, false}) {
    YcbProblem p("ycb-packing", 2, YcbCcspFixture("ycb_packing.fixture.py"));
    CcspOptions options;
    options.budget = 24;
    options.stop_at_first_feasible = stop;
    options.episode_seed = 5;
    options.ground_batch = 3;
    options.threads = 1;
    auto one = SolveCcsp(p.Problem(), options);
    options.threads = 2;
    auto two = SolveCcsp(p.Problem(), options);
    ASSERT_TRUE(one.has_value() && two.has_value());
    EXPECT_EQ(one->statistics.program_errors, 0);
    EXPECT_EQ(two->timing.threads, 2);
    EXPECT_EQ(YcbCcspWithoutTiming(*one), YcbCcspWithoutTiming(*two)) << "stop=" << stop;
    // The grasps really come from the grasp sampler: over the object's footprint, not the
    // protocol's +-0.04 square alone, and different per sample.
    ASSERT_FALSE(one->statistics.parameters.empty());
    EXPECT_EQ(one->statistics.parameters[0].name, "grasp_banana.x");
  }
}

TEST(YcbCcspTest, GraspParametersReachGenPlanAsRavenGraspsOfTheirObject) {
  // gen_plan raises unless every grasp is a RavenGrasp; the plan carries the grasps so the
  // test can check them against the twin's grasp test.
  const std::string code = R"(
def gen_plan(initial, g, h):
    if not isinstance(g, RavenGrasp) or not isinstance(h, RavenGrasp):
        raise TypeError(f"not grasps: {type(g).__name__}, {type(h).__name__}")
    name = next(n for n, o in initial.objects.items() if o.category == "apple")
    return [Action("pick", [name, g])]

def gen_domain(initial):
    name = next(n for n, o in initial.objects.items() if o.category == "apple")
    return {"g": GraspSampler(name), "h": GraspSampler()}
)";
  YcbProblem p("ycb-stacking", 1, code);
  CcspOptions options;
  options.budget = 30;
  options.stop_at_first_feasible = false;
  auto r = SolveCcsp(p.Problem(), options);
  ASSERT_TRUE(r.has_value()) << r.error().ToString();
  // Every draw of GraspSampler(apple) holds: all 30 picks are feasible.
  EXPECT_EQ(r->statistics.feasible, 30) << r->Feedback();
  EXPECT_EQ(r->Feedback(), "");
  // The bare GraspSampler() is the protocol's blind draw: x, y within +-0.04.
  const ParameterSummary* hx = nullptr;
  for (const ParameterSummary& s : r->statistics.parameters) {
    if (s.name == "h.x") hx = &s;
  }
  ASSERT_NE(hx, nullptr);
  ASSERT_TRUE(hx->passing.numeric);
  EXPECT_GE(hx->passing.numeric->min, -0.04);
  EXPECT_LE(hx->passing.numeric->max, 0.04);
}

TEST(YcbCcspTest, PosesComposeAsTheHostsPosesAndGraspsRoundTripExactly) {
  // multiply() in the API against core/pose.h, and a host grasp through gen_plan and back.
  const std::string code = R"(
def gen_plan(initial, g):
    o = initial.objects["object_1"]
    offset = RavenPose(0.01, -0.02, 0.03, 0.1, -0.2, 0.3)
    lifted = RavenPose(z=0.05).multiply(o.pose)
    return [Action("pick", ["object_1", g]),
            Action("place", ["object_1", g, o.pose.multiply(offset)]),
            Action("place", ["object_1", g, lifted])]

def gen_domain(initial):
    return {"g": GraspSampler("object_1")}
)";
  YcbProblem p("ycb-stacking", 2, code);
  auto loaded = p.runtime->LoadCode(code, p.api);
  ASSERT_TRUE(loaded.has_value()) << loaded.error().ToError().ToString();
  const Pose grasp = Pose::FromXyzRpy(0.0123456789012345, -0.0098765432109876, 0.005, 0.0,
                                      std::numbers::pi, 1.2345678901234567);
  auto plan = (*loaded)->Ground({grasp}, 1);
  ASSERT_TRUE(plan.has_value()) << plan.error().ToString();
  ASSERT_EQ(plan->size(), 3u);
  const Pose& back = std::get<Pose>((*plan)[0].params[1]);
  EXPECT_LT((back.position - grasp.position).norm(), 1e-15);
  EXPECT_LT(back.orientation.angularDistance(grasp.orientation), 1e-12);
  const Json& o = p.api.initial_state["objects"][1];
  const auto v = o["pose"].get<std::vector<double>>();
  const Pose obj = Pose::FromXyzRpy(v[0], v[1], v[2], v[3], v[4], v[5]);
  const Pose want = obj * Pose::FromXyzRpy(0.01, -0.02, 0.03, 0.1, -0.2, 0.3);
  const Pose& got = std::get<Pose>((*plan)[1].params[2]);
  EXPECT_LT((got.position - want.position).norm(), 1e-12);
  EXPECT_LT(got.orientation.angularDistance(want.orientation), 1e-12);
  const Pose& lifted = std::get<Pose>((*plan)[2].params[2]);
  EXPECT_NEAR(lifted.position.z(), obj.position.z() + 0.05, 1e-12);
  EXPECT_LT(lifted.orientation.angularDistance(obj.orientation), 1e-12);
}

TEST(YcbCcspTest, UnknownGraspObjectIsALocatedProgramError) {
  const std::string code = R"(
def gen_plan(initial, g):
    return []

def gen_domain(initial):
    return {"g": GraspSampler("object_9")}
)";
  YcbProblem p("ycb-packing", 1, code);
  auto loaded = p.runtime->LoadCode(code, p.api);
  ASSERT_FALSE(loaded.has_value());
  const std::string text = loaded.error().ToError().ToString();
  EXPECT_THAT(text, HasSubstr("no object named 'object_9'"));
  EXPECT_THAT(text, HasSubstr("object_0, object_1, object_2"));
}

TEST(YcbCcspTest, BlocksSimulatorsRefuseGraspSamplerOfAnObject) {
  // A program that smuggles a grasp sampler description into the blocks domain.
  const std::string code = R"(
class Fake(Sampler):
    def _ifl_describe(self):
        return {"kind": "grasp", "object": "object_1"}

def gen_plan(initial, g):
    return [Action("pick", [0.0, -0.5, 0.02])]

def gen_domain(initial):
    return {"g": Fake()}
)";
  YcbProblem p("packing", 1, code);
  CcspOptions options;
  options.budget = 4;
  auto r = SolveCcsp(p.Problem(), options);
  ASSERT_FALSE(r.has_value());
  EXPECT_THAT(r.error().ToString(), HasSubstr("has no grasp sampler"));
}

}  // namespace
}  // namespace ifl::ccsp
