// The domain-neutral layer (task_catalog.h, task_instance.h) on every registered task: suites,
// state text, simulators, plan validation, execution of hand-written fixture plans, and
// observation noise that leaves the truth alone.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/json.h"
#include "domains/drawing/drawing_task.h"
#include "domains/drawing/drawing_twin.h"
#include "domains/drawing/embodied_drawing_twin.h"
#include "domains/drawing/turtle_state.h"
#include "domains/task_catalog.h"
#include "domains/task_registry.h"

namespace ifl::domains {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

std::vector<std::string> Names(const std::vector<const CatalogEntry*>& entries) {
  std::vector<std::string> out;
  for (const CatalogEntry* e : entries) out.push_back(e->info.name);
  return out;
}

Plan FixturePlan(const std::string& file) {
  auto text = ReadFile("tests/data/plans/" + file);
  EXPECT_TRUE(text.has_value()) << file;
  auto j = ParseJson(text.value_or("[]"), file);
  EXPECT_TRUE(j.has_value());
  auto plan = PlanFromJson(*j, file);
  EXPECT_TRUE(plan.has_value()) << plan.error().ToString();
  return plan.value_or(Plan{});
}

TEST(TaskCatalogTest, SuitesHoldTheDocumentedTasks) {
  EXPECT_THAT(Names(*EntriesInSuite("drawing")),
              ElementsAre("star", "arrow", "letters", "enclosed"));
  EXPECT_THAT(Names(*EntriesInSuite("paper")),
              ElementsAre("star", "arrow", "letters", "enclosed", "pyramid", "line", "packing",
                          "unstack", "ycb-packing", "ycb-stacking"));
  const auto hard = *EntriesInSuite("hard");
  EXPECT_EQ(hard.size(), 6u);
  for (const CatalogEntry* e : hard) EXPECT_EQ(e->info.domain, "blocks");
  EXPECT_EQ(EntriesInSuite("all")->size(), 5u + AllTasks().size());  // + far-canvas
  const auto blocks_tasks = std::count_if(AllTasks().begin(), AllTasks().end(),
                                          [](const Task& t) { return t.domain == "blocks"; });
  EXPECT_EQ(EntriesInSuite("blocks")->size(), static_cast<std::size_t>(blocks_tasks));
  EXPECT_EQ(EntriesInSuite("ycb")->size(), AllTasks().size() - blocks_tasks);
  auto bad = EntriesInSuite("drawings");
  ASSERT_FALSE(bad.has_value());
  EXPECT_THAT(bad.error().ToString(),
              HasSubstr("valid suites: paper, drawing, blocks, ycb, hard, traps, all"));
}

TEST(TaskCatalogTest, TabletopEntriesPointAtTheRegistryTask) {
  for (const Task& t : AllTasks()) {
    const CatalogEntry* e = FindEntry(t.name);
    ASSERT_NE(e, nullptr) << t.name;
    EXPECT_EQ(e->tabletop, &t);
    EXPECT_EQ(e->info.goal, t.goal);
  }
  EXPECT_EQ(FindEntry("star")->tabletop, nullptr);
  EXPECT_EQ(FindEntry("star")->info.budget.paper_samples, 10000);
  EXPECT_EQ(FindEntry("star")->info.budget.max_env_steps, 50);
}

TEST(TaskCatalogTest, UnknownTaskListsTheValidNames) {
  auto r = MakeInstance("pentagram", 1);
  ASSERT_FALSE(r.has_value());
  EXPECT_THAT(r.error().ToString(), HasSubstr("unknown task 'pentagram'"));
  EXPECT_THAT(r.error().ToString(), HasSubstr("star, arrow, letters, enclosed, pyramid"));
}

class EveryTaskTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryTaskTest, StateTextIsDeterministicAndSeedDependent) {
  auto a = MakeInstance(GetParam(), 1);
  auto b = MakeInstance(GetParam(), 1);
  auto c = MakeInstance(GetParam(), 2);
  ASSERT_TRUE(a.has_value()) << a.error().ToString();
  ASSERT_TRUE(b.has_value() && c.has_value());
  const std::string text = (*a)->StateText();
  EXPECT_FALSE(text.empty());
  EXPECT_EQ(text, (*b)->StateText());
  EXPECT_NE(text, (*c)->StateText());
  const std::string prefix =
      (*a)->info().domain == "drawing" ? "TurtleState(obstacles=[" : "RavenBelief({";
  EXPECT_THAT(text, StartsWith(prefix));
  EXPECT_EQ((*a)->SceneJson(), (*a)->ObservedSceneJson());
  EXPECT_EQ((*a)->seed(), 1u);
}

TEST_P(EveryTaskTest, ProgramApiCarriesTheDomainFileAndTheInitialState) {
  auto inst = MakeInstance(GetParam(), 3);
  ASSERT_TRUE(inst.has_value());
  const ProgramApi api = (*inst)->MakeProgramApi();
  EXPECT_EQ(api.domain, (*inst)->info().domain);
  EXPECT_THAT(api.python_source, HasSubstr("def _ifl_initial(state)"));
  EXPECT_THAT(api.python_source, HasSubstr("class ContinuousSampler"));
  if (api.domain == "drawing") {
    EXPECT_THAT(api.python_source, HasSubstr("class TurtleState"));
    EXPECT_THAT(api.python_source, Not(HasSubstr("remove_obstacle")));
    // far-canvas (traps) has 3 obstacles, the paper's scenes 5
    EXPECT_EQ(api.initial_state["obstacles"].size(),
              (*inst)->info().name == "far-canvas" ? 3u : 5u);
  } else {
    EXPECT_THAT(api.python_source, HasSubstr("class RavenBelief"));
    EXPECT_FALSE(api.initial_state["objects"].empty());
    if (api.domain == "ycb") {
      EXPECT_THAT(api.python_source, HasSubstr("class RavenGrasp(RavenPose)"));
      EXPECT_THAT(api.python_source, HasSubstr("class GraspSampler(Sampler)"));
      EXPECT_THAT(api.python_source, HasSubstr("Action(\"pick\", [name, grasp])"));
      EXPECT_TRUE(api.initial_state["objects"][0].contains("bottom_offset"));
    } else {
      EXPECT_THAT(api.python_source, Not(HasSubstr("GraspSampler")));
    }
  }
}

TEST_P(EveryTaskTest, SimulatorsAreIndependentAndResettable) {
  auto inst = MakeInstance(GetParam(), 1);
  ASSERT_TRUE(inst.has_value());
  // An action no domain offers is a violation in every twin.
  const Action bogus{"teleport", {1.0, 2.0}};
  auto sim_a = (*inst)->MakeSimulator();
  auto sim_b = (*inst)->MakeSimulator();
  ASSERT_NE(sim_a, nullptr);
  EXPECT_FALSE(sim_a->Step(bogus, 0).empty());
  // A fresh simulator and a reset one answer the same for the same step.
  const Action probe = (*inst)->info().domain == "drawing"
                           ? Action{"draw_line", {-5.0, 50.0, 10.0, 50.0}}
                           : Action{"place", {0.0, -0.5, 0.02}};
  const auto first = sim_b->Step(probe, 0);
  sim_a->Reset();
  const auto again = sim_a->Step(probe, 0);
  ASSERT_EQ(first.size(), again.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i].message, again[i].message);
  EXPECT_FALSE(first.empty()) << "probe should violate (off-canvas line / place with nothing held)";
}

TEST_P(EveryTaskTest, ValidationRejectsAnotherDomainsSkill) {
  auto inst = MakeInstance(GetParam(), 1);
  ASSERT_TRUE(inst.has_value());
  const bool drawing = (*inst)->info().domain == "drawing";
  const Plan foreign{drawing ? Action{"pick", {0.0, -0.5, 0.02}}
                             : Action{"draw_line", {1.0, 2.0, 3.0, 4.0}}};
  auto r = (*inst)->ValidatePlan(foreign, "plan.json");
  ASSERT_FALSE(r.has_value());
  EXPECT_THAT(r.error().ToString(), HasSubstr("plan.json[0]"));
}

TEST_P(EveryTaskTest, TheEmptyPlanDoesNotMeetTheGoal) {
  auto inst = MakeInstance(GetParam(), 1);
  ASSERT_TRUE(inst.has_value());
  auto out = (*inst)->Execute(Plan{}, {});
  ASSERT_TRUE(out.has_value()) << out.error().ToString();
  EXPECT_FALSE(out->goal.met) << out->goal.reason;
  EXPECT_FALSE(out->goal.reason.empty());
  EXPECT_EQ(out->executed_actions, 0);
}

TEST_P(EveryTaskTest, ObservationNoiseChangesWhatAgentsSeeButNotTheTruth) {
  auto inst = MakeInstance(GetParam(), 1);
  ASSERT_TRUE(inst.has_value());
  const bool drawing = (*inst)->info().domain == "drawing";
  Rng rng(7);
  // large enough that the 2-decimal state text changes even for a three-object scene
  auto noisy = (*inst)->WithObservationNoise(drawing ? 2.0 : 0.03, rng);
  EXPECT_NE(noisy->StateText(), (*inst)->StateText());
  EXPECT_NE(noisy->ObservedSceneJson(), noisy->SceneJson());
  EXPECT_EQ(noisy->SceneJson(), (*inst)->SceneJson());
  EXPECT_NE(noisy->MakeProgramApi().initial_state, (*inst)->MakeProgramApi().initial_state);
  Rng rng2(7);
  EXPECT_EQ((*inst)->WithObservationNoise(drawing ? 2.0 : 0.03, rng2)->StateText(),
            noisy->StateText());
}

TEST_P(EveryTaskTest, SceneJsonLoadsBackToTheSameInstance) {
  auto inst = MakeInstance(GetParam(), 4);
  ASSERT_TRUE(inst.has_value());
  const Json j = Json::parse((*inst)->SceneJson().dump());
  auto loaded = FindEntry(GetParam())->load(j, "scene", {});
  ASSERT_TRUE(loaded.has_value()) << loaded.error().ToString();
  EXPECT_EQ((*loaded)->StateText(), (*inst)->StateText());
}

INSTANTIATE_TEST_SUITE_P(AllTasks, EveryTaskTest, ::testing::ValuesIn(CatalogNames()));

// Hand-written fixtures (not model answers), each met on seed 1.
class FixturePlanTest : public ::testing::TestWithParam<std::string> {};

TEST_P(FixturePlanTest, ExecutingTheFixtureMeetsTheGoal) {
  const std::string task = GetParam();
  auto inst = MakeInstance(task, 1);
  ASSERT_TRUE(inst.has_value());
  const Plan plan = FixturePlan(task + "_seed1.json");
  ASSERT_FALSE(plan.empty());
  ASSERT_TRUE((*inst)->ValidatePlan(plan, "fixture").has_value());
  auto sim = (*inst)->MakeSimulator();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    EXPECT_TRUE(sim->Step(plan[i], int(i)).empty()) << task << " step " << i;
  }
  auto out = (*inst)->Execute(plan, {.seed = 1});
  ASSERT_TRUE(out.has_value()) << out.error().ToString();
  EXPECT_TRUE(out->goal.met) << out->goal.reason;
  EXPECT_EQ(out->executed_actions, int(plan.size()));
  if ((*inst)->info().domain == "drawing") {
    EXPECT_EQ(out->final_state["drawn_lines"].size(), plan.size());
  } else {
    EXPECT_TRUE(out->final_state["held"].is_null());
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, FixturePlanTest,
                         ::testing::Values("star", "arrow", "letters", "enclosed", "pyramid",
                                           "line", "packing", "unstack", "unstack-deep",
                                           "pyramid-6", "tower-4", "packing-tight",
                                           "line-cluttered", "reach-corner"));

TEST(DrawingInstanceTest, ExecutionReplaysLinesAndMeasuresTheTruth) {
  auto inst = MakeInstance("star", 1);
  ASSERT_TRUE(inst.has_value());
  const Plan star = FixturePlan("star_seed1.json");
  // Drop a line: the star check fails with a reason naming the stroke count.
  const Plan four(star.begin(), star.begin() + 4);
  auto out = (*inst)->Execute(four, {});
  ASSERT_TRUE(out.has_value());
  EXPECT_FALSE(out->goal.met);
  EXPECT_EQ(out->final_state["drawn_lines"].size(), 4u);
  // The same lines judged for another drawing task do not pass.
  auto arrow = MakeInstance("arrow", 1);
  ASSERT_TRUE(arrow.has_value());
  EXPECT_FALSE((*arrow)->Execute(star, {})->goal.met);
  // A malformed action is an error, not a silent skip.
  auto bad = (*inst)->Execute(Plan{Action{"draw_line", {1.0, 2.0}}}, {});
  ASSERT_FALSE(bad.has_value());
  EXPECT_THAT(bad.error().ToString(), HasSubstr("plan[0]"));
}

TEST(DrawingInstanceTest, EmbodiedOptionGivesTheReachabilityTwin) {
  auto planar = MakeInstance("star", 1);
  auto embodied = MakeInstance("star", 1, {.embodied = true});
  ASSERT_TRUE(planar.has_value() && embodied.has_value());
  auto sp = (*planar)->MakeSimulator();
  auto se = (*embodied)->MakeSimulator();
  EXPECT_NE(dynamic_cast<drawing::DrawingTwin*>(sp.get()), nullptr);
  auto* twin = dynamic_cast<drawing::EmbodiedDrawingTwin*>(se.get());
  ASSERT_NE(twin, nullptr);
  // Both twins step the same line onto the same canvas.
  const Plan star = FixturePlan("star_seed1.json");
  for (std::size_t i = 0; i < star.size(); ++i) {
    sp->Step(star[i], int(i));
    se->Step(star[i], int(i));
  }
  EXPECT_EQ(twin->state(), dynamic_cast<drawing::DrawingTwin*>(sp.get())->state());
}

}  // namespace
}  // namespace ifl::domains
