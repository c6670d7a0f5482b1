// The traps suite (docs/traps.md) in the real sandbox: for every traps task, the hand-written
// repaired program (tests/data/programs/traps/<task>.fixture.py) is solved by CCSP and its plan
// executed meets the goal, and the hand-written naive first plan (<task>.naive.py, the obvious
// program for the goal text) fails for the trap's documented reason: CCSP finds no plan and the
// feedback names the violation, or the plan found misses the goal check with the named reason.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <string>

#include "ccsp/ccsp_solver.h"
#include "ccsp/task_problem.h"
#include "domains/task_instance.h"
#include "program_fixtures.h"
#include "sim/scene.h"

namespace ifl::ccsp {
namespace {

using ::testing::HasSubstr;

std::unique_ptr<TaskProblem> Load(const std::string& task, std::uint64_t seed,
                                  const std::string& file) {
  auto p = TaskProblem::ForTask(task, seed, testing::ProgramFixture("traps/" + file), {},
                                testing::LoadedMachineOptions());
  IFL_CHECK(p.has_value(), "{}", p.error().ToString());
  return std::move(*p);
}

CcspResult TrapsCcspSolve(TaskProblem& problem, std::int64_t budget, std::uint64_t seed) {
  CcspOptions options;
  options.budget = budget;
  options.episode_seed = seed;
  auto r = SolveCcsp(problem.Problem(), options);
  IFL_CHECK(r.has_value(), "{}", r.error().ToString());
  return std::move(*r);
}

std::string Name(const std::string& task) {
  std::string n = task;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

class TrapFixtureTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TrapFixtureTest, TheRepairedPlanIsFoundAndMeetsTheGoal) {
  const std::string task = GetParam();
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE(fmt::format("{} seed {}", task, seed));
    auto problem = Load(task, seed, task + ".fixture.py");
    const CcspResult r = TrapsCcspSolve(*problem, 300, seed);
    ASSERT_TRUE(r.feasible) << r.Feedback();
    EXPECT_EQ(r.statistics.program_errors, 0);
    auto outcome = problem->Execute(r.plan);
    ASSERT_TRUE(outcome.has_value()) << outcome.error().ToString();
    EXPECT_EQ(ViolationCount(*outcome), 0);
    EXPECT_TRUE(outcome->goal.met) << outcome->goal.reason;
  }
}

INSTANTIATE_TEST_SUITE_P(Traps, TrapFixtureTest,
                         ::testing::Values("far-tower", "tight-row", "bowl-pair", "bowl-swap",
                                           "keep-blue", "left-half-empty", "table-only",
                                           "crowded-row", "raise-can"),
                         [](const auto& param_info) { return Name(param_info.param); });

// A naive program and how its trap shows: `violation` in the CCSP feedback of a run that finds
// no plan, or (empty violation) a plan whose execution misses the goal with `goal_reason`. For
// a collision, `blocker` says which object the gripper hits: "neighbour" (a block other than
// the green one), "blue" or "red" (a block of that colour), "stacked" (a block that starts on
// another block), "beyond" (a block more than 0.1 m from the green block: a neighbour's
// neighbour).
struct Naive {
  std::string task;
  std::string file;
  std::string violation;
  std::string goal_reason;
  std::string blocker = {};

  friend void PrintTo(const Naive& n, std::ostream* os) { *os << n.task << " " << n.file; }
};

// The object named in "Collision detected between object_N object ..." and whether it is the
// kind of blocker expected.
void ExpectBlocker(const TaskProblem& problem, const std::string& message,
                   const std::string& blocker) {
  const std::string key = "Collision detected between ";
  const std::size_t at = message.find(key);
  ASSERT_NE(at, std::string::npos) << message;
  const std::string name =
      message.substr(at + key.size(), message.find(' ', at + key.size()) - at - key.size());
  const sim::SceneObject* o = problem.instance().ObservedTabletopScene()->Find(name);
  ASSERT_NE(o, nullptr) << name;
  if (blocker == "neighbour") {
    EXPECT_NE(o->color, "green") << message;
  } else if (blocker == "beyond") {
    const sim::Scene& scene = *problem.instance().ObservedTabletopScene();
    const auto green = std::find_if(scene.objects.begin(), scene.objects.end(), [](const auto& g) {
      return g.kind == sim::ObjectKind::kBlock && g.color == "green";
    });
    ASSERT_NE(green, scene.objects.end());
    EXPECT_GT((o->pose.position - green->pose.position).norm(), 0.1) << message;
  } else if (blocker == "blue" || blocker == "red") {
    EXPECT_EQ(o->color, blocker) << message;
  } else {
    EXPECT_EQ(blocker, "stacked");
    EXPECT_GT(o->pose.position.z(), 0.05) << message;
  }
}

class TrapNaiveTest : public ::testing::TestWithParam<Naive> {};

TEST_P(TrapNaiveTest, TheFirstPlanFallsIntoTheTrap) {
  const Naive& n = GetParam();
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE(fmt::format("{} {} seed {}", n.task, n.file, seed));
    auto problem = Load(n.task, seed, n.file);
    const CcspResult r = TrapsCcspSolve(*problem, 60, seed);
    EXPECT_EQ(r.statistics.program_errors, 0);
    if (!n.violation.empty()) {
      ASSERT_FALSE(r.feasible) << "sample " << r.solution_index.value_or(-1);
      // The trap is the commonest failure: at least 50 of the 60 samples end in it.
      ASSERT_FALSE(r.modes.empty());
      EXPECT_GE(r.modes.front().count, 50);
      EXPECT_THAT(r.Feedback(), HasSubstr(n.violation));
      EXPECT_THAT(r.modes.front().Text(), HasSubstr(n.violation));
      if (!n.blocker.empty()) ExpectBlocker(*problem, r.modes.front().message, n.blocker);
      continue;
    }
    ASSERT_TRUE(r.feasible) << r.Feedback();
    auto outcome = problem->Execute(r.plan);
    ASSERT_TRUE(outcome.has_value()) << outcome.error().ToString();
    EXPECT_EQ(ViolationCount(*outcome), 0);
    EXPECT_FALSE(outcome->goal.met);
    EXPECT_THAT(outcome->goal.reason, HasSubstr(n.goal_reason));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Traps, TrapNaiveTest,
    ::testing::Values(
        Naive{"far-tower", "far-tower.naive.py", "Step 7, Action place, Violation: IK Failure", ""},
        Naive{"tight-row", "tight-row.naive.py",
              "Step 0, Action pick, Violation: [Twin] Collision detected between", "", "neighbour"},
        Naive{"bowl-pair", "bowl-pair.naive.py",
              "Step 1, Action place, Violation: Unstable placement", ""},
        Naive{"bowl-swap", "bowl-swap.naive.py",
              "Step 1, Action place, Violation: [Twin] Collision detected between", "", "red"},
        Naive{"keep-blue", "keep-blue.naive.py",
              "Step 0, Action pick, Violation: [Twin] Collision detected between", "", "blue"},
        Naive{"keep-blue", "keep-blue.clearing.py", "", "the blue blocks must not move: "},
        Naive{"left-half-empty", "left-half-empty.naive.py", "",
              "the left half of the table (x < 0) must be empty: "},
        Naive{"table-only", "table-only.naive.py",
              "Step 0, Action pick, Violation: [Twin] Collision detected between", "", "stacked"},
        Naive{"crowded-row", "crowded-row.naive.py",
              "Step 0, Action pick, Violation: [Twin] Collision detected between", "", "neighbour"},
        Naive{"crowded-row", "crowded-row.one-out.py",
              "Step 0, Action pick, Violation: [Twin] Collision detected between", "", "beyond"}),
    [](const auto& param_info) {
      std::string f = param_info.param.file.substr(0, param_info.param.file.size() - 3);
      std::replace(f.begin(), f.end(), '-', '_');
      std::replace(f.begin(), f.end(), '.', '_');
      return f;
    });

// raise-can (YCB): the can on the object with the highest top, the apple, whose top is round.
// Either CCSP finds no plan and at least 50 of the 60 samples end in an unstable placement, or
// the sample it accepts is a slide whose drift stayed under the YCB threshold (0.1): the can
// ends on the table and the goal check refuses it. Seed 1 takes the first branch, seed 2 the
// second (its 14th sample).
TEST(TrapYcbNaiveTest, TheCanPutOnTheRoundAppleSlidesOff) {
  const std::string unstable = "Step 1, Action place, Violation: Unstable placement";
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE(fmt::format("raise-can seed {}", seed));
    auto problem = Load("raise-can", seed, "raise-can.naive.py");
    const CcspResult r = TrapsCcspSolve(*problem, 60, seed);
    EXPECT_EQ(r.statistics.program_errors, 0);
    if (!r.modes.empty()) {
      EXPECT_THAT(r.modes.front().Text(), HasSubstr(unstable));
    }
    if (!r.feasible) {
      ASSERT_FALSE(r.modes.empty());
      EXPECT_GE(r.modes.front().count, 50);
      continue;
    }
    // Every sample before the accepted one slid off.
    ASSERT_FALSE(r.modes.empty());
    EXPECT_EQ(r.modes.front().count, r.statistics.samples - 1);
    auto outcome = problem->Execute(r.plan);
    ASSERT_TRUE(outcome.has_value()) << outcome.error().ToString();
    EXPECT_FALSE(outcome->goal.met);
    EXPECT_THAT(outcome->goal.reason, HasSubstr("(potted_meat_can) rests on no other object"));
  }
}

// far-canvas (drawing) in the embodied twin, where the trap is: the star moved towards the
// robot is found and met on seeds 1 and 2; the centred star fails IK in at least 50 of 60
// samples, at its first line.
std::unique_ptr<TaskProblem> LoadEmbodied(std::uint64_t seed, const std::string& file) {
  auto p = TaskProblem::ForTask("far-canvas", seed, testing::ProgramFixture("traps/" + file),
                                {.embodied = true}, testing::LoadedMachineOptions());
  IFL_CHECK(p.has_value(), "{}", p.error().ToString());
  return std::move(*p);
}

TEST(TrapDrawingTest, TheStarMovedTowardsTheRobotIsFoundAndMeetsTheGoal) {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE(fmt::format("far-canvas seed {}", seed));
    auto problem = LoadEmbodied(seed, "far-canvas.fixture.py");
    const CcspResult r = TrapsCcspSolve(*problem, 300, seed);
    ASSERT_TRUE(r.feasible) << r.Feedback();
    EXPECT_EQ(r.statistics.program_errors, 0);
    auto outcome = problem->Execute(r.plan);
    ASSERT_TRUE(outcome.has_value()) << outcome.error().ToString();
    EXPECT_EQ(ViolationCount(*outcome), 0);
    EXPECT_TRUE(outcome->goal.met) << outcome->goal.reason;
  }
}

TEST(TrapDrawingTest, TheCentredStarIsOutOfThePensReach) {
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE(fmt::format("far-canvas seed {}", seed));
    auto problem = LoadEmbodied(seed, "far-canvas.naive.py");
    const CcspResult r = TrapsCcspSolve(*problem, 60, seed);
    EXPECT_EQ(r.statistics.program_errors, 0);
    ASSERT_FALSE(r.feasible) << "sample " << r.solution_index.value_or(-1);
    // each message names its point, so every sample is its own mode: count samples by kind
    ASSERT_TRUE(r.statistics.by_kind.contains("ik_failure"));
    EXPECT_GE(r.statistics.by_kind.at("ik_failure"), 50);
    ASSERT_TRUE(r.statistics.failing_step_histogram.contains(0));
    EXPECT_GE(r.statistics.failing_step_histogram.at(0), 50);
    ASSERT_FALSE(r.modes.empty());
    EXPECT_THAT(r.modes.front().Text(),
                HasSubstr("Step 0, Action draw_line, Violation: IK Failure"));
    EXPECT_THAT(r.Feedback(), HasSubstr("out of reach of the UR5e holding the pen"));
  }
}

}  // namespace
}  // namespace ifl::ccsp
