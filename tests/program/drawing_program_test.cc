// The drawing program API (src/domains/drawing/api.py) in the real sandboxed runtime: a
// hand-written star program loads against a seeded scene, its ParameterDomain has the
// declared types and bounds, and grounding gives five draw_line actions that the star goal
// check accepts (and the domain's twin steps).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <variant>

#include "core/json.h"
#include "domains/drawing/drawing_task.h"
#include "domains/drawing/drawing_twin.h"
#include "domains/drawing/program_api.h"
#include "domains/task_catalog.h"
#include "program/python_program.h"
#include "test_scene.h"

namespace ifl::program {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string StarFixture() {
  auto text = ReadFile("tests/data/programs/star_fixture.py");
  EXPECT_TRUE(text.has_value()) << text.error().ToString();
  return text.value_or("");
}

class DrawingProgram : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { runtime_ = new ProgramRuntime(testing::TestOptions()); }
  static void TearDownTestSuite() {
    delete runtime_;
    runtime_ = nullptr;
  }
  static ProgramRuntime* runtime_;
};
ProgramRuntime* DrawingProgram::runtime_ = nullptr;

TEST_F(DrawingProgram, StarFixtureLoadsWithATypedDomainAndGroundsToAStar) {
  auto instance = domains::MakeInstance("star", 1);
  ASSERT_TRUE(instance.has_value()) << instance.error().ToString();
  auto scene = drawing::TurtleStateFromJson(Json::parse((*instance)->SceneJson().dump()), "scene");
  ASSERT_TRUE(scene.has_value());
  const double largest = scene->Largest()->radius;

  auto program = runtime_->LoadCode(StarFixture(), (*instance)->MakeProgramApi());
  ASSERT_TRUE(program.has_value()) << program.error().FeedbackText();
  const ParameterDomain& domain = (*program)->domain();
  ASSERT_EQ(domain.size(), 4u);
  EXPECT_EQ(domain[0].name, "cx");
  EXPECT_EQ(domain[0].sampler, Sampler(ContinuousSampler{10.0, 90.0}));
  EXPECT_EQ(domain[1].name, "cy");
  EXPECT_EQ(domain[1].sampler, Sampler(ContinuousSampler{10.0, 90.0}));
  EXPECT_EQ(domain[2].name, "r");
  // gen_domain read the obstacles of the initial TurtleState.
  EXPECT_EQ(domain[2].sampler, Sampler(ContinuousSampler{5.0, std::max(6.0, largest)}));
  EXPECT_EQ(domain[3].name, "rotation");
  const auto* rotation = std::get_if<DiscreteSampler>(&domain[3].sampler);
  ASSERT_NE(rotation, nullptr);
  EXPECT_EQ(rotation->values.size(), 3u);

  auto plan = (*program)->Ground({50.0, 50.0, 20.0, 0.0}, 0);
  ASSERT_TRUE(plan.has_value()) << plan.error().ToString();
  ASSERT_EQ(plan->size(), 5u);
  for (const Action& a : *plan) {
    EXPECT_EQ(a.name, "draw_line");
    EXPECT_EQ(a.params.size(), 4u);
  }
  ASSERT_TRUE((*instance)->ValidatePlan(*plan, "grounded").has_value());
  // The geometry is a pentagram whatever the obstacles: judge the lines alone.
  drawing::DrawingTwin canvas(drawing::TurtleState{});
  canvas.Reset();
  for (std::size_t i = 0; i < plan->size(); ++i)
    EXPECT_TRUE(canvas.Step((*plan)[i], int(i)).empty());
  const drawing::GoalCheck star = drawing::CheckGoal(drawing::DrawingGoal::kStar, canvas.state());
  EXPECT_TRUE(star.passed) << star.reason;
  // Four of the lines are not a star.
  drawing::TurtleState four = canvas.state();
  four.drawn_lines.pop_back();
  EXPECT_FALSE(drawing::CheckGoal(drawing::DrawingGoal::kStar, four).passed);
}

TEST_F(DrawingProgram, TheApiHasNoRemoveObstacleAndTheStateIsReadOnly) {
  const domains::ProgramApi api =
      drawing::MakeProgramApi(drawing::TurtleState{{{"obstacle_0", 30.0, 40.0, 5.0, "red"}}, {}});
  EXPECT_THAT(api.python_source, Not(HasSubstr("remove_obstacle")));
  EXPECT_THAT(api.python_source, HasSubstr("[0, 100]"));
  constexpr const char* kMutate = R"(
def gen_plan(initial, x):
    initial.obstacles[0].x_pos = x
    return [Action("draw_line", [0, 0, x, x])]

def gen_domain(initial):
    return {"x": ContinuousSampler(0, 10)}
)";
  auto program = runtime_->LoadCode(kMutate, api);
  ASSERT_TRUE(program.has_value()) << program.error().FeedbackText();
  auto plan = (*program)->Ground({1.0}, 0);
  ASSERT_FALSE(plan.has_value());
  EXPECT_THAT(plan.error().ToString(), HasSubstr("read-only"));
}

}  // namespace
}  // namespace ifl::program
