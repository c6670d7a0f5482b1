// Own goals (methods/goal_instance.h), task files (methods/task_file.h) and the judge model
// (agents/goal_judge.h): the goal replaces the catalog sentence, predicates decide exactly,
// the judge with fixture replies (met, not met, malformed once then valid, malformed twice →
// judge_error), the example task files and their hand-written plans, and malformed task files
// each a located one-line error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "agents/goal_judge.h"
#include "core/json.h"
#include "domains/task_catalog.h"
#include "methods/goal_instance.h"
#include "methods/task_file.h"
#include "methods/task_inputs.h"
#include "scripted_provider.h"

namespace ifl::methods {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

Plan LoadPlan(const std::string& path) {
  auto j = ReadJsonFile(path);
  EXPECT_TRUE(j.has_value()) << path;
  auto plan = PlanFromJson(j.value_or(Json::array()), path);
  EXPECT_TRUE(plan.has_value()) << (plan ? "" : plan.error().ToString());
  return plan.value_or(Plan{});
}

// The pink block of unstack seed 1 into the green bowl (object_4 and object_2 of that scene).
Plan PinkIntoBowl(const domains::TaskInstance& instance) {
  const Json scene = Json::parse(instance.SceneJson().dump());
  Vec3 pink = Vec3::Zero(), bowl = Vec3::Zero();
  for (const Json& o : scene["objects"]) {
    const auto p = o["pose"];
    if (o["name"] == "object_4") pink = Vec3(p[0], p[1], p[2]);
    if (o["name"] == "object_2") bowl = Vec3(p[0], p[1], p[2]);
  }
  return Plan{Action{"pick", {pink.x(), pink.y(), pink.z()}},
              Action{"place", {bowl.x(), bowl.y(), bowl.z() + 0.01}}};
}

std::unique_ptr<domains::TaskInstance> Unstack1() {
  auto instance = domains::MakeInstance("unstack", 1);
  EXPECT_TRUE(instance.has_value());
  return std::move(*instance);
}

TEST(OwnGoal, ReplacesTheCatalogSentenceAndNamesTheEpisode) {
  GoalOptions options;
  options.goal = "Put the pink block in the green bowl";
  auto instance = WithGoal(Unstack1(), options);
  EXPECT_EQ(instance->info().goal, "Put the pink block in the green bowl");
  EXPECT_THAT(instance->info().name, ::testing::MatchesRegex("unstack~goal-[0-9a-f]{8}"));
  auto api = instance->MakeProgramApi();
  auto inputs = MakeTaskInputs(*instance, api);
  ASSERT_TRUE(inputs.has_value());
  EXPECT_EQ(inputs->goal, "Put the pink block in the green bowl");  // what the agents read
  // Another goal text names another episode; the catalog's own goal keeps name and check.
  options.goal = "Put the teal block in the green bowl";
  EXPECT_NE(WithGoal(Unstack1(), options)->info().name, instance->info().name);
  options.goal = "Put the green block in the green bowl";
  auto same = WithGoal(Unstack1(), options);
  EXPECT_EQ(same->info().name, "unstack");
  auto out = same->Execute(Plan{}, {});
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->goal.judged_by, "check");
}

TEST(OwnGoal, PredicatesDecideExactlyOnTheFinalState) {
  GoalOptions options;
  options.goal = "Put the pink block in the green bowl";
  options.predicates.push_back(*constraints::ParseFormula("Inside(object_4, object_2)"));
  auto instance = WithGoal(Unstack1(), options);
  auto out = instance->Execute(PinkIntoBowl(*instance), {});
  ASSERT_TRUE(out.has_value()) << out.error().ToString();
  EXPECT_TRUE(out->goal.met) << out->goal.reason;
  EXPECT_EQ(out->goal.judged_by, "predicates");
  EXPECT_THAT(out->goal.reason, HasSubstr("object_4"));
  EXPECT_EQ(out->goal.details["predicates"]["truth"], "true");
  auto none = instance->Execute(Plan{}, {});
  ASSERT_TRUE(none.has_value());
  EXPECT_FALSE(none->goal.met);
  EXPECT_EQ(none->goal.judged_by, "predicates");
  EXPECT_THAT(none->goal.reason, HasSubstr("Inside(object_4, object_2) is false"));
}

TEST(OwnGoal, WithoutPredicatesOrJudgeThereIsNoVerdict) {
  GoalOptions options;
  options.goal = "Put the pink block in the green bowl";
  options.predicates.push_back(*constraints::ParseFormula("Levitates(object_4)"));
  auto instance = WithGoal(Unstack1(), options);
  auto out = instance->Execute(PinkIntoBowl(*instance), {});
  ASSERT_TRUE(out.has_value());
  EXPECT_FALSE(out->goal.met);
  EXPECT_EQ(out->goal.judged_by, "none");
  EXPECT_THAT(out->goal.reason, HasSubstr("unknown predicate 'Levitates'"));
}

struct JudgeCase {
  std::vector<std::string> replies;
  bool met;
  bool error;
};

domains::GoalResult Judge(const std::vector<std::string>& replies,
                          std::shared_ptr<testing::ScriptedProvider>* keep = nullptr) {
  auto provider = std::make_shared<testing::ScriptedProvider>();
  for (const std::string& r : replies) provider->Add("judge", r);
  GoalOptions options;
  options.goal = "Put the pink block in the green bowl";
  options.judge = provider;
  options.judge_spec = "fixture:judge";
  auto instance = WithGoal(Unstack1(), options);
  auto out = instance->Execute(PinkIntoBowl(*instance), {});
  EXPECT_TRUE(out.has_value());
  if (keep != nullptr) *keep = provider;
  return out ? out->goal : domains::GoalResult{};
}

TEST(GoalJudge, FixtureVerdicts) {
  const std::string met =
      R"({"met": true, "reason": "object_4 rests in object_2", "objects": ["object_4", "object_2"]})";
  const std::string not_met =
      R"({"met": false, "reason": "object_4 is on the table", "objects": ["object_4"]})";
  std::shared_ptr<testing::ScriptedProvider> provider;
  domains::GoalResult g = Judge({met}, &provider);
  EXPECT_TRUE(g.met);
  EXPECT_EQ(g.judged_by, "judge");
  EXPECT_EQ(g.reason, "object_4 rests in object_2");
  EXPECT_EQ(g.details["judge"]["verdict"]["objects"], Json::array({"object_4", "object_2"}));
  EXPECT_EQ(g.details["judge"]["exchanges"].size(), 1u);
  // The prompt carries the goal and both states.
  ASSERT_EQ(provider->calls().size(), 1u);
  const std::string prompt = provider->calls()[0].messages.back().text;
  EXPECT_THAT(prompt, HasSubstr("Put the pink block in the green bowl"));
  EXPECT_THAT(prompt, HasSubstr("Initial state:\nRavenBelief("));
  EXPECT_THAT(prompt, HasSubstr("Final state:\nRavenBelief("));
  EXPECT_NE(prompt.find("RavenBelief("), prompt.rfind("RavenBelief("));

  g = Judge({not_met});
  EXPECT_FALSE(g.met);
  EXPECT_FALSE(g.judge_error);

  g = Judge({"Yes, the goal is met.", met}, &provider);  // malformed once, then valid
  EXPECT_TRUE(g.met);
  EXPECT_FALSE(g.judge_error);
  EXPECT_EQ(provider->calls().size(), 2u);
  EXPECT_EQ(g.details["judge"]["exchanges"].size(), 2u);

  g = Judge({"yes", R"({"met": "yes", "reason": "ok", "objects": []})"});  // malformed twice
  EXPECT_FALSE(g.met);
  EXPECT_TRUE(g.judge_error);
  EXPECT_THAT(g.reason, ::testing::StartsWith("judge_error: "));
}

TEST(GoalJudge, StrictVerdicts) {
  EXPECT_TRUE(agents::ParseJudgeVerdict(R"({"met": true, "reason": "r", "objects": []})"));
  EXPECT_TRUE(agents::ParseJudgeVerdict(
      "```json\n{\"met\": false, \"reason\": \"r\", \"objects\": [\"a\"]}\n```"));
  for (const char* bad : {"yes", R"({"met": true})", R"({"met": 1, "reason": "r", "objects": []})",
                          R"({"met": true, "reason": "", "objects": []})",
                          R"({"met": true, "reason": "r", "objects": [1]})",
                          R"({"met": true, "reason": "r", "objects": [], "score": 1})",
                          R"(The verdict: {"met": true, "reason": "r", "objects": []})"}) {
    EXPECT_FALSE(agents::ParseJudgeVerdict(bad).has_value()) << bad;
  }
}

// ---- task files ------------------------------------------------------------------------

struct Example {
  std::string file;
  std::string pass_plan;
  std::string fail_plan;  // empty: none
  std::string fail_reason;
  std::uint64_t seed = 1;
};

TEST(TaskFiles, ExamplesParseValidateAndTheirPlansPassOrFailAsStated) {
  const std::vector<Example> examples = {
      {"sort-into-bowls", "sort-into-bowls.plan.json", "sort-into-bowls.wrong.plan.json",
       "Inside(object_3, object_0) is false"},
      {"line-without-blue", "line-without-blue.plan.json", "line-without-blue.wrong.plan.json",
       "Unmoved(object_3) is false"},
      {"two-towers", "two-towers.seed1.plan.json", "", ""},
      {"square-around-smallest", "square-around-smallest.plan.json",
       "square-around-smallest.wrong.plan.json", "Encloses(obstacle_1) is false"},
  };
  for (const Example& e : examples) {
    SCOPED_TRACE(e.file);
    auto file = LoadTaskFile("examples/tasks/" + e.file + ".toml");
    ASSERT_TRUE(file.has_value()) << file.error().ToString();
    EXPECT_FALSE(file->predicates.empty());
    auto instance = MakeTaskFileInstance(*file, e.seed, {}, nullptr, "none");
    ASSERT_TRUE(instance.has_value()) << instance.error().ToString();
    EXPECT_EQ((*instance)->info().name, e.file);
    EXPECT_EQ((*instance)->info().goal, file->goal);
    const Plan pass = LoadPlan("examples/tasks/" + e.pass_plan);
    ASSERT_TRUE((*instance)->ValidatePlan(pass, e.pass_plan).has_value());
    auto out = (*instance)->Execute(pass, {.place_noise_stddev = 0.0, .seed = e.seed});
    ASSERT_TRUE(out.has_value()) << out.error().ToString();
    EXPECT_TRUE(out->goal.met) << out->goal.reason;
    EXPECT_EQ(out->goal.judged_by, "predicates");
    for (const auto& step : out->step_violations) EXPECT_TRUE(step.empty());
    if (e.fail_plan.empty()) continue;
    auto bad = (*instance)->Execute(LoadPlan("examples/tasks/" + e.fail_plan), {});
    ASSERT_TRUE(bad.has_value());
    EXPECT_FALSE(bad->goal.met);
    EXPECT_THAT(bad->goal.reason, HasSubstr(e.fail_reason));
  }
}

TEST(TaskFiles, GeneratedScenesAreSeeded) {
  auto file = LoadTaskFile("examples/tasks/two-towers.toml");
  ASSERT_TRUE(file.has_value()) << file.error().ToString();
  auto a = MakeTaskFileInstance(*file, 1, {}, nullptr, "none");
  auto b = MakeTaskFileInstance(*file, 1, {}, nullptr, "none");
  auto c = MakeTaskFileInstance(*file, 2, {}, nullptr, "none");
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ((*a)->StateText(), (*b)->StateText());
  EXPECT_NE((*a)->StateText(), (*c)->StateText());
}

// fuzz/task_file crash-a15c69ed: a stack of three blocks read the bottom block through a
// reference into the scene's objects while appending to them (heap-use-after-free under ASan).
TEST(TaskFiles, GeneratedStackOfThreeStandsOnItsBottomBlock) {
  SceneGenerator spec;
  spec.bowls = {"green"};
  spec.blocks = {"red", "red", "blue"};
  spec.stacks = {3};
  spec.spacing = 0.1;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    auto scene = GenerateScene(spec, seed);
    ASSERT_TRUE(scene.has_value()) << scene.error().ToString();
    ASSERT_EQ(scene->objects.size(), 4u);
    const Vec3 bottom = scene->objects[1].pose.position;
    for (std::size_t k = 2; k < 4; ++k) {
      const Vec3 p = scene->objects[k].pose.position;
      EXPECT_DOUBLE_EQ(p.x(), bottom.x()) << "seed " << seed << ", block " << k;
      EXPECT_DOUBLE_EQ(p.y(), bottom.y()) << "seed " << seed << ", block " << k;
      EXPECT_GT(p.z(), scene->objects[k - 1].pose.position.z());
    }
  }
}

struct Malformed {
  std::string name;
  std::string text;
  std::string message;  // a fragment of the error
};

TEST(TaskFiles, MalformedFilesAreLocatedOneLineErrors) {
  const std::string head = "name = \"t\"\ndomain = \"blocks\"\ngoal = \"g\"\n";
  const std::string obj =
      "[[scene.objects]]\nname = \"object_0\"\ncategory = \"block\"\ncolor = \"red\"\n";
  const std::vector<Malformed> cases = {
      {"toml-syntax", "name = \"t\ndomain = 1\n", ""},
      {"missing-name", "domain = \"blocks\"\ngoal = \"g\"\n", "missing key 'name'"},
      {"bad-domain", "name = \"t\"\ndomain = \"kitchen\"\ngoal = \"g\"\n",
       "unknown domain 'kitchen'"},
      {"empty-goal", "name = \"t\"\ndomain = \"blocks\"\ngoal = \"  \"\n", "'goal' is empty"},
      {"catalog-name", "name = \"unstack\"\ndomain = \"blocks\"\ngoal = \"g\"\n", "catalog task"},
      {"unknown-key", head + "colour = \"red\"\n", "unknown key 'colour'"},
      {"no-scene", head, "missing [scene]"},
      {"two-scenes", head + "[scene]\nfile = \"x.json\"\n[scene.generate]\nblocks = [\"red\"]\n",
       "exactly one scene source"},
      {"unknown-category",
       head + "[[scene.objects]]\nname = \"object_0\"\ncategory = \"cup\"\ncolor = "
              "\"red\"\nposition = [0, -0.5, 0.02]\n",
       "unknown category 'cup'"},
      {"unknown-colour",
       head + "[[scene.objects]]\nname = \"object_0\"\ncategory = \"block\"\ncolor = "
              "\"mauve\"\nposition = [0, -0.5, 0.02]\n",
       "unknown colour 'mauve'"},
      {"nan", head + obj + "position = [nan, -0.5, 0.02]\n", "must be finite"},
      {"inf", head + obj + "position = [0.0, -inf, 0.02]\n", "must be finite"},
      {"off-table", head + obj + "position = [0.5, -0.5, 0.02]\n", "off the table"},
      {"interpenetrating",
       head + obj + "position = [0.0, -0.5, 0.02]\n" +
           "[[scene.objects]]\nname = \"object_1\"\ncategory = \"block\"\ncolor = "
           "\"blue\"\nposition = [0.01, -0.5, 0.02]\n",
       "object_0 and object_1 interpenetrate by 0.0300 m"},
      {"floating", head + obj + "position = [0.0, -0.5, 0.2]\n", "object_0 floats"},
      {"duplicate",
       head + obj + "position = [0.0, -0.5, 0.02]\n" + obj + "position = [0.1, -0.5, 0.02]\n",
       "duplicate object name 'object_0'"},
      {"pose-size", head + obj + "position = [0.0, -0.5]\n", "expected an array of 3 numbers"},
      {"too-many",
       head + "[scene.generate]\nblocks = [" +
           [] {
             std::string s;
             for (int i = 0; i < 30; ++i) s += std::string(i ? ", " : "") + "\"red\"";
             return s;
           }() +
           "]\n",
       "at most 24"},
      {"bad-stack", head + "[scene.generate]\nblocks = [\"red\"]\nstacks = [3]\n",
       "the stacks need 3 blocks"},
      {"bad-predicate",
       head + "predicates = [\"On(object_0, \"]\n" + obj + "position = [0.0, -0.5, 0.02]\n", ""},
      {"bad-budget", head + "[budget]\nsamples = -5\n" + obj + "position = [0.0, -0.5, 0.02]\n",
       "'samples' must be an integer"},
      {"obstacle-off-canvas",
       "name = \"t\"\ndomain = \"drawing\"\ngoal = \"g\"\n[[scene.obstacles]]\nname = "
       "\"obstacle_0\"\nx = 98.0\ny = 50.0\nradius = 5.0\ncolor = \"red\"\n",
       "leaves the canvas"},
      {"drawing-objects",
       "name = \"t\"\ndomain = \"drawing\"\ngoal = \"g\"\n" + obj +
           "position = [0.0, -0.5, 0.02]\n",
       "obstacles, not objects"},
      {"missing-scene-file", head + "[scene]\nfile = \"nope.json\"\n", "nope.json"},
  };
  const fs::path dir = fs::temp_directory_path() / ("ifl_taskfiles_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::regex located(R"(^.*\.toml:\d+(:\d+)?.*$)");
  for (const Malformed& m : cases) {
    SCOPED_TRACE(m.name);
    const fs::path p = dir / (m.name + ".toml");
    std::ofstream(p) << m.text;
    auto file = LoadTaskFile(p);
    if (file) {
      // A scene that parses must still fail when it is instantiated (generated scenes).
      auto instance = MakeTaskFileInstance(*file, 1, {}, nullptr, "none");
      ASSERT_FALSE(instance.has_value()) << "accepted " << m.name;
      continue;
    }
    const std::string line = file.error().ToString();
    EXPECT_EQ(line.find('\n'), std::string::npos) << line;
    EXPECT_TRUE(std::regex_match(line, located)) << line;
    EXPECT_THAT(line, HasSubstr(p.string()));
    EXPECT_THAT(line, HasSubstr(m.message));
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ifl::methods
