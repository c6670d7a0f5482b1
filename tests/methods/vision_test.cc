// The VLM goal check (--goal-check vlm|both) and --vision: the renders of the scene reach the
// OpenAI request body as vision content parts (an in-process fake OpenAI server, whose verdict
// replies are hand-written fixtures, not model output), who decides under vlm and under both,
// and the initial-scene pictures on the planner's and PRoC3S's first prompts only.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "agents/planner.h"
#include "agents/program_writer.h"
#include "domains/task_catalog.h"
#include "fake_openai_server.h"
#include "llm/openai_provider.h"
#include "methods/goal_instance.h"
#include "methods/method_registry.h"
#include "methods/scene_pictures.h"
#include "methods/task_inputs.h"
#include "render/image.h"
#include "scripted_provider.h"

namespace ifl::methods {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::unique_ptr<domains::TaskInstance> UnstackSeed1() {
  auto instance = domains::MakeInstance("unstack", 1);
  EXPECT_TRUE(instance.has_value());
  return std::move(*instance);
}

// The pink block of unstack seed 1 (object_4) into the green bowl (object_2).
Plan PinkIntoGreenBowl(const domains::TaskInstance& instance) {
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

std::shared_ptr<llm::Provider> OpenAiClient(const llm::testing::FakeOpenAiServer& server) {
  auto client = llm::OpenAiProvider::Create("fake-vlm", server.base_url(), {});
  EXPECT_TRUE(client.has_value()) << client.error().ToString();
  return std::shared_ptr<llm::Provider>(std::move(*client));
}

// A PNG data URL's picture.
render::Image PictureOf(const Json& part) {
  EXPECT_EQ(part["type"], "image_url");
  const std::string url = part["image_url"]["url"];
  EXPECT_THAT(url, StartsWith("data:image/png;base64,"));
  auto bytes = llm::DecodeBase64(url.substr(std::string("data:image/png;base64,").size()));
  EXPECT_TRUE(bytes.has_value());
  auto image = render::DecodePng(bytes.value_or(""), "image_url");
  EXPECT_TRUE(image.has_value()) << image.error().ToString();
  return image.value_or(render::Image{});
}

// Fixture verdicts of the fake VLM (hand-written).
const char kFixtureMet[] =
    R"({"met": true, "reason": "fixture verdict: object_4 rests in object_2", "objects": ["object_4", "object_2"]})";
const char kFixtureNotMet[] =
    R"({"met": false, "reason": "fixture verdict: the blocks are still stacked", "objects": ["object_4"]})";

TEST(VlmGoalCheck, TheRendersReachTheOpenAiRequestBodyAndTheVlmDecides) {
  llm::testing::FakeOpenAiServer server;
  server.Push(200, llm::testing::FakeOpenAiServer::CompletionBody(kFixtureMet));
  GoalOptions options;
  options.goal_check = GoalCheck::kVlm;
  options.judge = OpenAiClient(server);
  options.judge_spec = "openai:fake-vlm@" + server.base_url();
  auto instance = WithGoal(UnstackSeed1(), options);
  EXPECT_EQ(instance->info().name, "unstack");  // the goal check is not part of the task name
  auto out = instance->Execute(PinkIntoGreenBowl(*instance), {});
  ASSERT_TRUE(out.has_value()) << out.error().ToString();

  const auto received = server.received();
  ASSERT_EQ(received.size(), 1u);
  const Json& content = received[0].body["messages"][0]["content"];
  ASSERT_TRUE(content.is_array());
  ASSERT_EQ(content.size(), 5u);  // the prompt, then before front/top and after front/top
  EXPECT_EQ(content[0]["type"], "text");
  EXPECT_THAT(content[0]["text"].get<std::string>(), HasSubstr(instance->info().goal));
  std::vector<render::Image> pictures;
  for (int i = 1; i <= 4; ++i) pictures.push_back(PictureOf(content[i]));
  for (const render::Image& p : pictures) {
    EXPECT_EQ(p.width, kPictureWidth);
    EXPECT_EQ(p.height, kPictureHeight);
  }
  EXPECT_NE(pictures[0], pictures[1]);  // front and top differ
  EXPECT_NE(pictures[1], pictures[3]);  // the pink block moved: before and after differ

  // The unstack goal (every block on the table) is not met by moving one block: the
  // programmatic check says no, the VLM's fixture verdict yes, and under vlm the VLM decides.
  EXPECT_TRUE(out->goal.met) << out->goal.reason;
  EXPECT_EQ(out->goal.judged_by, "vlm");
  const Json& verdicts = out->goal.details["verdicts"];
  EXPECT_EQ(verdicts["programmatic"]["judged_by"], "check");
  EXPECT_FALSE(verdicts["programmatic"]["met"].get<bool>());
  EXPECT_TRUE(verdicts["vlm"]["met"].get<bool>());
  EXPECT_FALSE(verdicts["agree"].get<bool>());
  // The record keeps the exchange without the image bytes.
  const Json& image = out->goal.details["exchanges"][0]["messages"][0]["images"][3];
  EXPECT_FALSE(image.contains("data"));
  EXPECT_GT(image["base64_chars"].get<int>(), 1000);
}

TEST(VlmGoalCheck, UnderBothTheProgrammaticVerdictDecidesAndTheVlmsIsKept) {
  llm::testing::FakeOpenAiServer server;
  server.Push(200, llm::testing::FakeOpenAiServer::CompletionBody(kFixtureNotMet));
  GoalOptions options;
  options.goal_check = GoalCheck::kBoth;
  options.judge = OpenAiClient(server);
  auto instance = WithGoal(UnstackSeed1(), options);
  auto out = instance->Execute(PinkIntoGreenBowl(*instance), {});
  ASSERT_TRUE(out.has_value()) << out.error().ToString();
  EXPECT_EQ(server.received().size(), 1u);
  EXPECT_FALSE(out->goal.met);
  EXPECT_EQ(out->goal.judged_by, "check");
  const Json& verdicts = out->goal.details["verdicts"];
  EXPECT_FALSE(verdicts["vlm"]["met"].get<bool>());
  EXPECT_TRUE(verdicts["agree"].get<bool>());
  EXPECT_EQ(out->goal.details["vlm"]["verdict"]["reason"],
            "fixture verdict: the blocks are still stacked");
}

TEST(VlmGoalCheck, AnUnusableVerdictIsAJudgeErrorNeverASuccess) {
  llm::testing::FakeOpenAiServer server;
  server.Push(200, llm::testing::FakeOpenAiServer::CompletionBody("Yes."));
  server.Push(200, llm::testing::FakeOpenAiServer::CompletionBody("Yes, really."));
  GoalOptions options;
  options.goal_check = GoalCheck::kVlm;
  options.judge = OpenAiClient(server);
  auto instance = WithGoal(UnstackSeed1(), options);
  auto out = instance->Execute(PinkIntoGreenBowl(*instance), {});
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(server.received().size(), 2u);  // one re-ask
  EXPECT_FALSE(out->goal.met);
  EXPECT_TRUE(out->goal.judge_error);
  EXPECT_THAT(out->goal.reason, StartsWith("judge_error:"));
  EXPECT_FALSE(out->goal.details["verdicts"].contains("agree"));
  EXPECT_EQ(ParseGoalCheck("both").value(), GoalCheck::kBoth);
  EXPECT_FALSE(ParseGoalCheck("vision").has_value());
}

// Hand-written fixture replies (not model output).
const char kFixturePlanner[] =
    "Subgoals:\n```json\n[{\"id\": \"n1\", \"type\": \"action\", \"inputs\": [\"goal\"], "
    "\"output\": \"Pick object_4\"}]\n```\n";
const char kFixtureProgram[] =
    "```python\ndef gen_plan(initial):\n    return []\n\n\ndef gen_domain(initial):\n"
    "    return {}\n```\n";

TEST(Vision, OnlyTheFirstPromptsCarryTheInitialScenePictures) {
  auto instance = UnstackSeed1();
  const auto api = instance->MakeProgramApi();
  auto plain = MakeTaskInputs(*instance, api);
  auto seeing = MakeTaskInputs(*instance, api, /*vision=*/true);
  ASSERT_TRUE(plain.has_value() && seeing.has_value()) << seeing.error().ToString();
  EXPECT_TRUE(plain->scene_pictures.empty());
  ASSERT_EQ(seeing->scene_pictures.size(), 2u);  // front, top

  testing::ScriptedProvider provider;
  for (int i = 0; i < 2; ++i) provider.Add("planner", kFixturePlanner);
  for (int i = 0; i < 2; ++i) provider.Add("proc3s", kFixtureProgram);
  provider.Add("proc3s", kFixtureProgram);
  agents::AgentContext context;
  context.provider = &provider;
  ASSERT_TRUE(agents::ConstructGraph(context, *plain).has_value());
  ASSERT_TRUE(agents::ConstructGraph(context, *seeing).has_value());
  agents::ProgramWriter writer(*seeing);
  ASSERT_TRUE(writer.Write(context).has_value());
  ASSERT_TRUE(writer.Revise(context, "fixture feedback").has_value());
  const auto& calls = provider.calls();
  ASSERT_EQ(calls.size(), 4u);
  const llm::Message& without = calls[0].messages.back();
  const llm::Message& with = calls[1].messages.back();
  EXPECT_TRUE(without.images.empty());
  EXPECT_EQ(with.images, seeing->scene_pictures);
  EXPECT_EQ(with.text, without.text + std::string(agents::kScenePicturesNote));
  // PRoC3S: the pictures on its first prompt, kept in the chat history, none added later.
  EXPECT_EQ(calls[2].messages.back().images.size(), 2u);
  EXPECT_EQ(calls[3].messages[1].images.size(), 2u);
  EXPECT_TRUE(calls[3].messages.back().images.empty());
}

TEST(Vision, MethodKeysAndRefusals) {
  MethodOptions options;
  for (const char* name : {"instructflow~vision", "proc3s~vision",
                           "instructflow~sampler=guided~vision", "instructflow-guided~vision"}) {
    auto method = MakeMethod(name, options);
    ASSERT_TRUE(method.has_value()) << name << ": " << method.error().ToString();
    EXPECT_EQ((*method)->Name(), name);
  }
  EXPECT_FALSE(MakeMethod("cap~vision", options).has_value());
  auto star = domains::MakeInstance("star", 1);
  ASSERT_TRUE(star.has_value());
  auto inputs = MakeTaskInputs(**star, (*star)->MakeProgramApi(), /*vision=*/true);
  ASSERT_FALSE(inputs.has_value());
  EXPECT_THAT(inputs.error().message, HasSubstr("no tabletop scene"));
}

}  // namespace
}  // namespace ifl::methods
