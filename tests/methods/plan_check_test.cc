// CheckProgram on a YCB program whose grasps come from GraspSampler(object): the failing samples
// shown to the model are drawn with the simulator's grasp source, as CCSP draws them. Regression:
// the search for failure examples drew without one and aborted a recorded model episode
// ("GraspSampler('object_1') needs a grasp source") after the round's CCSP had failed.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <variant>

#include "domains/task_catalog.h"
#include "methods/plan_check.h"
#include "program/python_program.h"

namespace ifl::methods {
namespace {

// Hand-written test program (not model output): the banana, picked with a grasp drawn for it,
// is placed far beyond the arm's reach, so every sample fails at the place.
constexpr const char* kOutOfReachProgram = R"py(
def _banana(initial):
    return sorted(n for n, o in initial.objects.items() if o.category == "banana")[0]


def gen_plan(initial, grasp, dx):
    banana = _banana(initial)
    far = RavenPose(x=1.5 + dx, y=0.0, z=initial.objects[banana].bottom_offset)
    return [Action("pick", [banana, grasp]), Action("place", [banana, grasp, far])]


def gen_domain(initial):
    return {"grasp": GraspSampler(_banana(initial)), "dx": ContinuousSampler(0.0, 0.1)}
)py";

TEST(PlanCheckTest, FailureExamplesOfAYcbProgramDrawItsGraspsFromTheSimulator) {
  auto instance = domains::MakeInstance("ycb-packing", 1);
  ASSERT_TRUE(instance) << instance.error().ToString();
  program::RuntimeOptions runtime_options;
  runtime_options.limits.start_timeout = std::chrono::milliseconds(60'000);
  runtime_options.limits.call_timeout = std::chrono::milliseconds(4'000);
  program::ProgramRuntime runtime(runtime_options);
  PlanCheckOptions options;
  options.budget = 20;
  options.episode_seed = 1;
  auto check = CheckProgram(kOutOfReachProgram, **instance, runtime, options);
  ASSERT_TRUE(check) << check.error().ToString();
  EXPECT_EQ(check->outcome, CheckOutcome::kInfeasible) << check->feedback;
  ASSERT_FALSE(check->examples.empty()) << check->feedback;
  const Plan& plan = check->examples.front().plan;
  ASSERT_FALSE(plan.empty());
  ASSERT_EQ(plan[0].params.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<Pose>(plan[0].params[1]));
}

}  // namespace
}  // namespace ifl::methods
