#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "domains/blocks/program_api.h"
#include "program/python_program.h"
#include "test_scene.h"

namespace ifl::program {
namespace {

using ::testing::HasSubstr;

// Paper Figure 5 (Unstack, after repair), with a gen_domain the figure does not show.
constexpr const char* kUnstackReply = R"(The yellow and teal blocks are on top of the green block.
```python
def gen_plan(initial: RavenBelief,
             x_clear1: float, y_clear1: float,
             x_clear2: float, y_clear2: float,
             x_offset: float, y_offset: float):
    plan = []

    # subgoal 1: Pick object_6 (the yellow block)
    block6 = initial.objects["object_6"]
    plan.append(Action("pick", block6.pose.point))

    # subgoal 2: Place object_6 at a clear location
    plan.append(Action("place", [x_clear1, y_clear1, block6.pose.point[2]]))

    # subgoal 3: Pick object_5 (the teal block)
    block5 = initial.objects["object_5"]
    plan.append(Action("pick", block5.pose.point))

    # subgoal 4: Place object_5 at a clear location
    plan.append(Action("place", [x_clear2, y_clear2, block5.pose.point[2]]))

    # subgoal 5: Pick object_4 (the green block)
    block4 = initial.objects["object_4"]
    plan.append(Action("pick", block4.pose.point))

    # subgoal 6: Place object_4 into object_7 (the green bowl)
    bowl7 = initial.objects["object_7"]
    x, y, z = bowl7.pose.point
    plan.append(Action("place", [x + x_offset, y + y_offset, z]))

    return plan
```
and the domain:
```python
def gen_domain(initial: RavenBelief):
    return {
        "x_clear1": ContinuousSampler(TABLE_BOUNDS[0][0], TABLE_BOUNDS[0][1]),
        "y_clear1": ContinuousSampler(TABLE_BOUNDS[1][0], TABLE_BOUNDS[1][1]),
        "x_clear2": ContinuousSampler(TABLE_BOUNDS[0][0], TABLE_BOUNDS[0][1]),
        "y_clear2": ContinuousSampler(TABLE_BOUNDS[1][0], TABLE_BOUNDS[1][1]),
        "x_offset": ContinuousSampler(-0.02, 0.02),
        "y_offset": ContinuousSampler(-0.02, 0.02),
    }
```
)";

// Paper Figure 8 (Pyramid) as printed: gen_domain has an `offset_y` gen_plan does not take.
constexpr const char* kPyramidFigure = R"(
def gen_plan(initial: RavenBelief,
    base_x: float, base_y: float,
    offset_x: float):
    plan = []
    blocks = [obj for obj in initial.objects.values() if obj.category == "block"]
    block1, block2, block3 = blocks[:3]
    plan.append(Action("pick", block1.pose.point))
    plan.append(Action("place", [base_x, base_y, block1.pose.point[2]]))
    plan.append(Action("pick", block2.pose.point))
    plan.append(Action("place", [base_x + offset_x, base_y, block2.pose.point[2]]))
    plan.append(Action("pick", block3.pose.point))
    plan.append(Action("place", [base_x + offset_x / 2, base_y, block1.pose.point[2] + BLOCK_SIZE]))
    return plan

def gen_domain(initial: RavenBelief):
    return {
        "base_x": ContinuousSampler(TABLE_BOUNDS[0][0], TABLE_BOUNDS[0][1] - BLOCK_SIZE),
        "base_y": ContinuousSampler(TABLE_BOUNDS[1][0], TABLE_BOUNDS[1][1]),
        "offset_x": ContinuousSampler(BLOCK_SIZE, BLOCK_SIZE * 2),
        "offset_y": ContinuousSampler(0, BLOCK_SIZE),
    }
)";

std::string FixedPyramid() {
  // The repair of the paper: offset_x in (0, BLOCK_SIZE), and no unused offset_y.
  std::string code = kPyramidFigure;
  const std::string from = R"(        "offset_x": ContinuousSampler(BLOCK_SIZE, BLOCK_SIZE * 2),
        "offset_y": ContinuousSampler(0, BLOCK_SIZE),
)";
  code.replace(code.find(from), from.size(),
               "        \"offset_x\": ContinuousSampler(0, BLOCK_SIZE),\n");
  return code;
}

class Runtime : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { runtime_ = new ProgramRuntime(testing::TestOptions()); }
  static void TearDownTestSuite() {
    delete runtime_;
    runtime_ = nullptr;
  }
  static ProgramRuntime* runtime_;
};
ProgramRuntime* Runtime::runtime_ = nullptr;

TEST_F(Runtime, UnstackFigureGroundsToTheExpectedActions) {
  auto program = runtime_->Load(kUnstackReply, testing::UnstackApi());
  ASSERT_TRUE(program.has_value()) << program.error().FeedbackText();
  const ParameterDomain& domain = (*program)->domain();
  ASSERT_EQ(domain.size(), 6u);
  EXPECT_EQ(domain[0].name, "x_clear1");
  EXPECT_EQ(domain[0].sampler, (Sampler{ContinuousSampler{-0.3, 0.3}}));
  EXPECT_EQ(domain[3].sampler, (Sampler{ContinuousSampler{-0.8, -0.2}}));
  EXPECT_EQ(domain[5].name, "y_offset");

  auto plan = (*program)->Ground({-0.2, -0.7, 0.25, -0.3, 0.01, -0.01}, 0);
  ASSERT_TRUE(plan.has_value()) << plan.error().ToString();
  const Plan expected = {
      {"pick", {0.1, -0.5, 0.10}}, {"place", {-0.2, -0.7, 0.10}},
      {"pick", {0.1, -0.5, 0.06}}, {"place", {0.25, -0.3, 0.06}},
      {"pick", {0.1, -0.5, 0.02}}, {"place", {-0.15 + 0.01, -0.6 - 0.01, 0.03}},
  };
  EXPECT_EQ(*plan, expected);
}

TEST_F(Runtime, PyramidFigureAsPrintedIsRejectedWithTheMismatchedKey) {
  auto program = runtime_->LoadCode(kPyramidFigure, testing::UnstackApi());
  ASSERT_FALSE(program.has_value());
  EXPECT_EQ(program.error().kind, ProgramErrorKind::kInvalid);
  EXPECT_THAT(program.error().message, HasSubstr("offset_y"));
}

TEST_F(Runtime, FixedPyramidGroundsToTheExpectedActions) {
  auto program = runtime_->LoadCode(FixedPyramid(), testing::UnstackApi());
  ASSERT_TRUE(program.has_value()) << program.error().FeedbackText();
  ASSERT_EQ((*program)->domain().size(), 3u);
  EXPECT_EQ((*program)->domain()[2].sampler, (Sampler{ContinuousSampler{0.0, 0.04}}));
  auto plan = (*program)->Ground({0.0, -0.5, 0.04}, 0);
  ASSERT_TRUE(plan.has_value()) << plan.error().ToString();
  // The first three blocks in scene order: object_4, object_5, object_6.
  const Plan expected = {
      {"pick", {0.1, -0.5, 0.02}}, {"place", {0.0, -0.5, 0.02}},
      {"pick", {0.1, -0.5, 0.06}}, {"place", {0.04, -0.5, 0.06}},
      {"pick", {0.1, -0.5, 0.10}}, {"place", {0.02, -0.5, 0.02 + 0.04}},
  };
  EXPECT_EQ(*plan, expected);
}

constexpr const char* kSampling = R"(
import random

def gen_plan(initial, name: str, x: float):
    jitter = ContinuousSampler(-0.01, 0.01).sample()
    pick = DiscreteSampler(["a", "b", "c", "d"]).sample()
    r = random.random()
    return [Action("pick", [x + jitter, -0.5, 0.02]), Action(name, [pick, r])]

def gen_domain(initial):
    return {"name": DiscreteSampler(["place", "push"]), "x": ContinuousSampler(-0.1, 0.1)}
)";

TEST_F(Runtime, SamplingInsideTheProgramIsAPureFunctionOfTheCallSeed) {
  const domains::ProgramApi api = testing::UnstackApi();
  auto a = runtime_->LoadCode(kSampling, api);
  auto b = runtime_->LoadCode(kSampling, api);
  ASSERT_TRUE(a.has_value()) << a.error().FeedbackText();
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ((*a)->domain()[0].sampler,
            (Sampler{DiscreteSampler{{std::string("place"), std::string("push")}}}));
  std::vector<ParameterVector> params;
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t i = 0; i < 50; ++i) {
    params.push_back({std::string(i % 2 ? "push" : "place"), 0.001 * static_cast<double>(i)});
    seeds.push_back(1000 + i % 10);
  }
  auto ra = (*a)->GroundBatch(params, seeds);
  auto rb = (*b)->GroundBatch(params, seeds);
  ASSERT_EQ(ra.size(), 50u);
  for (std::size_t i = 0; i < ra.size(); ++i) {
    ASSERT_TRUE(ra[i].has_value()) << ra[i].error().ToString();
    ASSERT_TRUE(rb[i].has_value());
    EXPECT_EQ(*ra[i], *rb[i]) << i;
    // The same call alone gives the same answer as inside the batch.
    EXPECT_EQ(*(*a)->Ground(params[i], seeds[i]), *ra[i]);
  }
  // Different seeds draw differently.
  EXPECT_NE(*(*a)->Ground(params[0], 1), *(*a)->Ground(params[0], 2));
}

TEST_F(Runtime, OneFailingCallDoesNotAffectTheOthersOfABatch) {
  constexpr const char* kCode = R"(def gen_plan(initial, x):
    if x < 0:
        return [Action("pick", [1 / 0])]
    if x > 0.5:
        while True:
            pass
    return [Action("pick", [x, -0.5, 0.02])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-1, 1)}
)";
  auto program = runtime_->LoadCode(kCode, testing::UnstackApi());
  ASSERT_TRUE(program.has_value()) << program.error().FeedbackText();
  auto results =
      (*program)->GroundBatchDetailed({{0.1}, {-0.1}, {0.2}, {0.9}, {0.3}}, {1, 2, 3, 4, 5});
  ASSERT_EQ(results.size(), 5u);
  ASSERT_TRUE(results[0].has_value());
  EXPECT_EQ((*results[0])[0], (Action{"pick", {0.1, -0.5, 0.02}}));
  ASSERT_FALSE(results[1].has_value());
  EXPECT_EQ(results[1].error().kind, ProgramErrorKind::kException);
  EXPECT_EQ(results[1].error().line, 3);
  EXPECT_THAT(results[1].error().traceback, HasSubstr("File \"<program>\", line 3, in gen_plan"));
  EXPECT_THAT(results[1].error().traceback, HasSubstr("return [Action(\"pick\", [1 / 0])]"));
  EXPECT_THAT(results[1].error().traceback, HasSubstr("ZeroDivisionError: division by zero"));
  ASSERT_TRUE(results[2].has_value());
  ASSERT_FALSE(results[3].has_value());
  EXPECT_EQ(results[3].error().kind, ProgramErrorKind::kTimeout);
  ASSERT_TRUE(results[4].has_value()) << results[4].error().FeedbackText();
  EXPECT_EQ((*results[4])[0], (Action{"pick", {0.3, -0.5, 0.02}}));
  EXPECT_EQ((*program)->replacements(), 1);
  // As an ifl::Error the kind survives.
  auto plain = (*program)->Ground({-0.5}, 0);
  ASSERT_FALSE(plain.has_value());
  EXPECT_EQ(KindOf(plain.error()), ProgramErrorKind::kException);
  EXPECT_EQ(plain.error().where, "program[exception]:3");
}

TEST_F(Runtime, PosesAndStringsComeBackTyped) {
  constexpr const char* kCode = R"(def gen_plan(initial, target: str, yaw: float):
    goal = RavenPose(0.1, -0.4, 0.02, 0.0, 0.0, yaw)
    return [Action("place", [target, goal]), Action("wait", (np.float64(1.5), np.int64(2)))]

def gen_domain(initial):
    return {"target": DiscreteSampler(list(initial.objects.keys())),
            "yaw": ContinuousSampler(-math.pi, math.pi)}
)";
  auto program = runtime_->LoadCode(kCode, testing::UnstackApi());
  ASSERT_TRUE(program.has_value()) << program.error().FeedbackText();
  const auto& d = std::get<DiscreteSampler>((*program)->domain()[0].sampler);
  ASSERT_EQ(d.values.size(), 5u);
  EXPECT_EQ(d.values[0], ActionParam(std::string("object_4")));
  auto plan = (*program)->Ground({std::string("object_5"), 0.5}, 0);
  ASSERT_TRUE(plan.has_value()) << plan.error().ToString();
  ASSERT_EQ(plan->size(), 2u);
  EXPECT_EQ((*plan)[0].params[0], ActionParam(std::string("object_5")));
  const Pose& pose = std::get<Pose>((*plan)[0].params[1]);
  EXPECT_NEAR(pose.position.y(), -0.4, 1e-12);
  EXPECT_NEAR(pose.Euler()[2], 0.5, 1e-12);
  EXPECT_EQ((*plan)[1], (Action{"wait", {1.5, 2.0}}));
}

TEST_F(Runtime, SyntaxErrorsPointAtTheModelsLine) {
  auto program = runtime_->Load(
      "```python\ndef gen_plan(initial, x):\n    return [\n\n"
      "def gen_domain(initial):\n    return {}\n```",
      testing::UnstackApi());
  ASSERT_FALSE(program.has_value());
  EXPECT_EQ(program.error().kind, ProgramErrorKind::kSyntax);
  EXPECT_GT(program.error().line, 0);
  EXPECT_THAT(program.error().traceback, HasSubstr("File \"<program>\", line"));
}

TEST_F(Runtime, AReplyWithoutCodeIsNoCode) {
  auto program = runtime_->Load("I would pick the green block.", testing::UnstackApi());
  ASSERT_FALSE(program.has_value());
  EXPECT_EQ(program.error().kind, ProgramErrorKind::kNoCode);
}

TEST_F(Runtime, EachProgramGetsAFreshNamespace) {
  const domains::ProgramApi api = testing::UnstackApi();
  auto first = runtime_->LoadCode(R"(LEAK = 41
def helper():
    return 1
def gen_plan(initial):
    return []
def gen_domain(initial):
    return {}
)",
                                  api);
  ASSERT_TRUE(first.has_value()) << first.error().FeedbackText();
  // A later program that forgets to define helper() does not silently reuse the old one.
  auto second = runtime_->LoadCode(R"(def gen_plan(initial):
    return [Action("x", [helper()])]
def gen_domain(initial):
    return {}
)",
                                   api);
  ASSERT_TRUE(second.has_value());
  auto plan = (*second)->GroundDetailed({}, 0);
  ASSERT_FALSE(plan.has_value());
  EXPECT_THAT(plan.error().message, HasSubstr("NameError"));
}

}  // namespace
}  // namespace ifl::program
