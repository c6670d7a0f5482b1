// The InstructFlow loop end to end on the live twin and sandbox, driven by hand-written
// fixture replies (tests/data/fixtures/*.fixture.jsonl, NOT model output): success in round 0;
// collision -> constraint -> revision with reasoning nodes -> repaired program that succeeds;
// a program error -> traceback feedback; a malformed graph -> a re-ask; the feedback budget;
// and a complete episode record.
#include <fmt/core.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "domains/blocks/blocks_instance.h"
#include "domains/task_registry.h"
#include "llm/accounting.h"
#include "llm/record_provider.h"
#include "llm/replay_provider.h"
#include "methods/episode_record.h"
#include "methods/instructflow_method.h"
#include "scripted_provider.h"

namespace ifl::methods {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

using sim::Rgba;

sim::Scene StackedScene(bool covered) {
  sim::Scene scene;
  auto add = [&](std::string name, sim::ObjectKind kind, std::string color, Rgba rgba, double x,
                 double y, double z) {
    scene.objects.push_back(
        {std::move(name), kind, std::move(color), rgba, Pose::FromXyzRpy(x, y, z, 0, 0, 0)});
  };
  add("object_4", sim::ObjectKind::kBlock, "green", {0, 1, 0, 1}, 0.1, -0.5, 0.02);
  if (covered) {
    add("object_5", sim::ObjectKind::kBlock, "teal", {0, 0.5, 0.5, 1}, 0.1, -0.5, 0.06);
    add("object_6", sim::ObjectKind::kBlock, "yellow", {1, 1, 0, 1}, 0.1, -0.5, 0.10);
  }
  add("object_7", sim::ObjectKind::kBowl, "green", {0, 1, 0, 1}, -0.15, -0.6, 0.03);
  add("object_8", sim::ObjectKind::kBlock, "red", {1, 0, 0, 1}, -0.1, -0.35, 0.02);
  return scene;
}

std::unique_ptr<domains::TaskInstance> StackedInstance(bool covered) {
  auto instance =
      blocks::MakeTabletopInstance(*domains::FindTask("unstack"), StackedScene(covered), 7);
  EXPECT_TRUE(instance) << instance.error().ToString();
  return std::move(*instance);
}

struct Episode {
  EpisodeOutcome outcome;
  std::shared_ptr<testing::ScriptedProvider> provider;
};

program::RuntimeOptions TestRuntimeOptions() {
  program::RuntimeOptions o;
  o.limits.start_timeout = std::chrono::milliseconds(60'000);
  o.limits.load_timeout = std::chrono::milliseconds(20'000);
  o.limits.call_timeout = std::chrono::milliseconds(4'000);
  return o;
}

program::ProgramRuntime& Runtime() {
  static program::ProgramRuntime runtime(TestRuntimeOptions());
  return runtime;
}

Result<EpisodeOutcome> RunWith(llm::Provider& provider, bool covered, int max_rounds) {
  InstructFlowOptions options;
  options.max_feedback_rounds = max_rounds;
  options.budget = 40;
  InstructFlowMethod method(options);
  const auto instance = StackedInstance(covered);
  EpisodeSpec spec{instance.get(), 7, provider.Describe()};
  MethodServices services{&provider, &Runtime(), nullptr, {}};
  return method.RunEpisode(spec, services);
}

// `record_to`: also record the answers as a transcript (llm::RecordProvider).
Episode RunFixture(const std::string& fixture, bool covered, int max_rounds = 5,
                   const std::filesystem::path& record_to = {}, bool guided = false) {
  auto loaded = testing::ScriptedProvider::Load(testing::FixturePath(fixture));
  EXPECT_TRUE(loaded) << loaded.error().ToString();
  auto scripted = std::make_shared<testing::ScriptedProvider>(std::move(*loaded));
  std::shared_ptr<llm::Provider> inner = scripted;
  if (!record_to.empty()) inner = std::make_shared<llm::RecordProvider>(inner, record_to);
  llm::AccountedProvider provider(inner, nullptr);
  auto& runtime = Runtime();
  InstructFlowOptions options;
  options.max_feedback_rounds = max_rounds;
  options.budget = 40;
  if (guided) {
    options.guided = true;
    options.sampler = ccsp::StrategyKind::kGuided;
  }
  InstructFlowMethod method(options);
  const auto instance = StackedInstance(covered);
  EpisodeSpec spec{instance.get(), 7, "fixture:" + fixture};
  MethodServices services{&provider, &runtime, nullptr, {}};
  auto outcome = method.RunEpisode(spec, services);
  EXPECT_TRUE(outcome) << outcome.error().ToString();
  EXPECT_TRUE(MissingRecordFields(outcome->record).empty())
      << ::testing::PrintToString(MissingRecordFields(outcome->record));
  return {std::move(*outcome), scripted};
}

std::vector<std::string> Roles(const testing::ScriptedProvider& p) {
  std::vector<std::string> out;
  for (const auto& c : p.calls()) out.push_back(c.role);
  return out;
}

TEST(InstructFlowLoop, SuccessInRoundZero) {
  auto e = RunFixture("success_round0.fixture.jsonl", /*covered=*/false);
  EXPECT_TRUE(e.outcome.success) << e.outcome.reason;
  EXPECT_EQ(e.outcome.status, "success");
  EXPECT_EQ(e.outcome.feedback_rounds, 0);
  EXPECT_EQ(Roles(*e.provider), (std::vector<std::string>{"planner", "codegen"}));
  const Json& r = e.outcome.record;
  ASSERT_EQ(r["rounds"].size(), 1u);
  EXPECT_EQ(r["rounds"][0]["check"]["outcome"], "success");
  EXPECT_TRUE(r["rounds"][0]["check"]["goal"]["met"].get<bool>());
  EXPECT_TRUE(r["rounds"][0]["check"]["ccsp"]["feasible"].get<bool>());
  EXPECT_EQ(r["tokens"]["total"]["calls"], 2);
  EXPECT_EQ(r["tokens"]["total"]["prompt_tokens"], 200);
}

TEST(InstructFlowLoop, CollisionConstraintRevisionAndRepair) {
  auto e = RunFixture("collision_repair.fixture.jsonl", /*covered=*/true);
  EXPECT_TRUE(e.outcome.success) << e.outcome.reason;
  EXPECT_EQ(e.outcome.feedback_rounds, 1);
  EXPECT_EQ(Roles(*e.provider),
            (std::vector<std::string>{"planner", "codegen", "constraints", "planner", "codegen"}));
  const Json& r0 = e.outcome.record["rounds"][0];
  EXPECT_EQ(r0["check"]["outcome"], "infeasible");
  EXPECT_THAT(r0["check"]["feedback"].get<std::string>(), HasSubstr("Collision"));
  // The diagnostics name the covering blocks and their heights.
  EXPECT_THAT(r0["diagnostics"].get<std::string>(), HasSubstr("objects stacked on object_4"));
  EXPECT_THAT(r0["diagnostics"].get<std::string>(), HasSubstr("x_offset: failing"));
  EXPECT_THAT(r0["constraint"]["printed"].get<std::string>(),
              HasSubstr("ClearOf(gripper, object_5)"));
  // The constraint generator saw the feedback, the program and the diagnostics.
  const std::string& cg_prompt = e.provider->calls()[2].messages[1].text;
  EXPECT_THAT(cg_prompt, HasSubstr("occurrences: Step 0, Action pick"));
  EXPECT_THAT(cg_prompt, HasSubstr("# Subgoal 1: Pick object_4"));
  EXPECT_THAT(cg_prompt, HasSubstr("objects stacked on object_4: object_5"));
  // The planner's revision got the constraint; the new graph has reasoning nodes upstream.
  EXPECT_THAT(e.provider->calls()[3].messages[1].text, HasSubstr("ClearOf(gripper, object_5)"));
  const Json& r1 = e.outcome.record["rounds"][1];
  EXPECT_EQ(r1["graph"]["computed_nodes"], Json::array({"n3"}));
  EXPECT_EQ(r1["graph"]["diff"]["added"].size(), 6u);
  EXPECT_EQ(r1["graph"]["diff"]["rewritten_subgoals"], Json::array({1, 2, 3, 4}));
  // The repair prompt asked for those blocks only; the diff is recorded.
  EXPECT_THAT(e.provider->calls()[4].messages[1].text, HasSubstr("subgoals 1, 2, 3, 4"));
  EXPECT_GT(r1["program"]["lines_changed"].get<int>(), 0);
  EXPECT_EQ(r1["check"]["outcome"], "success");
  EXPECT_TRUE(r1["check"]["goal"]["met"].get<bool>());
  // The paper's InstructFlow records the evidence check but keeps its revision prompt.
  EXPECT_EQ(r0["constraint"]["evidence"].size(), 3u);
  EXPECT_THAT(e.provider->calls()[3].messages[1].text, Not(HasSubstr("Evidence check")));
  EXPECT_EQ(r1["check"]["ccsp"]["strategy"], "rejection");
}

TEST(InstructFlowLoop, GuidedVariantGivesTheEvidenceToThePlannerAndSamplesGuided) {
  auto e = RunFixture("collision_repair.fixture.jsonl", /*covered=*/true, 5, {}, /*guided=*/true);
  EXPECT_TRUE(e.outcome.success) << e.outcome.reason;
  EXPECT_EQ(e.outcome.record["method"], "instructflow-guided");
  EXPECT_EQ(e.outcome.record["options"]["sampler"], "guided");
  const Json& evidence = e.outcome.record["rounds"][0]["constraint"]["evidence"];
  ASSERT_EQ(evidence.size(), 3u);
  // ClearOf(gripper, object_5): the gripper is not an object of the state.
  EXPECT_FALSE(evidence[0]["checkable"].get<bool>());
  EXPECT_THAT(evidence[0]["summary"].get<std::string>(), HasSubstr("constraint:1:"));
  // Before(place(object_6), pick(object_5)): round 0's plans never move object_6.
  EXPECT_EQ(evidence[1]["summary"], "holds on 0/40 failing and 0/0 passing samples");
  EXPECT_FALSE(evidence[1]["contradicted"].get<bool>());
  const std::string& revision = e.provider->calls()[3].messages[1].text;
  EXPECT_THAT(revision, HasSubstr("Evidence check of the constraint"));
  EXPECT_THAT(revision, HasSubstr("holds on 0/40 failing"));
  const Json& r1 = e.outcome.record["rounds"][1]["check"]["ccsp"];
  EXPECT_EQ(r1["strategy"], "guided");
  // The two Before atoms guide round 1 as pre-physics checks; its plans satisfy them.
  EXPECT_EQ(r1["guidance"]["checks"].size(), 3u);
  EXPECT_EQ(r1["redraws"], 0);
}

// Issue 18's episode-level test: round 1's program samples its clear spots over a wide domain,
// most of it off the table or on other objects; the constraint reply stated the narrow region
// as intervals on those parameters (hand-written fixture). Uniform sampling needs many
// samples; the guided variant narrows the domain with the intervals and needs far fewer.
TEST(InstructFlowLoop, AnIntervalConstraintNarrowsTheNextRoundAndItNeedsFewerSamples) {
  auto uniform = RunFixture("narrowing_repair.fixture.jsonl", /*covered=*/true);
  auto guided = RunFixture("narrowing_repair.fixture.jsonl", /*covered=*/true, 5, {}, true);
  for (const auto* e : {&uniform, &guided}) {
    EXPECT_TRUE(e->outcome.success) << e->outcome.reason;
    EXPECT_EQ(e->outcome.feedback_rounds, 1);
  }
  const Json& u1 = uniform.outcome.record["rounds"][1]["check"]["ccsp"];
  const Json& g1 = guided.outcome.record["rounds"][1]["check"]["ccsp"];
  EXPECT_EQ(u1["strategy"], "rejection");
  EXPECT_EQ(g1["strategy"], "guided");
  const auto narrowed = g1["guidance"]["narrowed"];
  ASSERT_EQ(narrowed.size(), 2u) << g1["guidance"].dump();
  for (const Json& n : narrowed) {
    EXPECT_THAT(n["parameter"].get<std::string>(), ::testing::StartsWith("x_clear"));
    EXPECT_EQ(n["to"], Json::array({0.20, 0.24}));
  }
  const std::int64_t u = u1["samples_used"].get<std::int64_t>();
  const std::int64_t g = g1["samples_used"].get<std::int64_t>();
  RecordProperty("uniform_samples", std::to_string(u));
  RecordProperty("guided_samples", std::to_string(g));
  EXPECT_GE(u, 5 * g) << "uniform " << u << " samples, guided " << g;
}

TEST(InstructFlowLoop, ProgramErrorGivesTracebackFeedback) {
  auto e = RunFixture("program_error.fixture.jsonl", /*covered=*/false);
  EXPECT_TRUE(e.outcome.success) << e.outcome.reason;
  const Json& r0 = e.outcome.record["rounds"][0];
  EXPECT_EQ(r0["check"]["outcome"], "program_error");
  const std::string& cg_prompt = e.provider->calls()[2].messages[1].text;
  EXPECT_THAT(cg_prompt, HasSubstr("KeyError"));
  EXPECT_THAT(cg_prompt, HasSubstr("Traceback"));
  EXPECT_THAT(cg_prompt, HasSubstr("object_44"));
}

TEST(InstructFlowLoop, MalformedGraphIsReasked) {
  auto e = RunFixture("malformed_graph.fixture.jsonl", /*covered=*/false);
  EXPECT_TRUE(e.outcome.success) << e.outcome.reason;
  EXPECT_EQ(Roles(*e.provider), (std::vector<std::string>{"planner", "planner", "codegen"}));
  const Json& ex = e.outcome.record["exchanges"];
  ASSERT_EQ(ex.size(), 3u);
  EXPECT_EQ(ex[0]["attempt"], 1);
  EXPECT_THAT(ex[0]["error"].get<std::string>(), HasSubstr("n9"));
  EXPECT_EQ(ex[1]["attempt"], 2);
  EXPECT_TRUE(ex[1]["error"].is_null());
  EXPECT_THAT(e.provider->calls()[1].messages.back().text, HasSubstr("n9"));
}

TEST(InstructFlowLoop, FeedbackBudgetIsRespected) {
  auto e = RunFixture("budget.fixture.jsonl", /*covered=*/true, /*max_rounds=*/2);
  EXPECT_FALSE(e.outcome.success);
  EXPECT_EQ(e.outcome.status, "failure");
  EXPECT_EQ(e.outcome.feedback_rounds, 2);
  EXPECT_EQ(e.outcome.record["rounds"].size(), 3u);
  // Round 0, 2 feedback rounds; no constraint call after the last round.
  EXPECT_EQ(Roles(*e.provider),
            (std::vector<std::string>{"planner", "codegen", "constraints", "planner", "codegen",
                                      "constraints", "planner", "codegen"}));
  EXPECT_FALSE(e.outcome.record["rounds"][2].contains("constraint"));
  EXPECT_THAT(e.outcome.reason, HasSubstr("2 feedback rounds"));
}

// Table 4's noisy feedback: the perturbation reaches the constraint generator's prompt and
// the record keeps both texts.
TEST(InstructFlowLoop, PerturbedFeedbackIsWhatTheModelReads) {
  auto loaded =
      testing::ScriptedProvider::Load(testing::FixturePath("collision_repair.fixture.jsonl"));
  ASSERT_TRUE(loaded) << loaded.error().ToString();
  testing::ScriptedProvider provider(std::move(*loaded));
  InstructFlowOptions options;
  options.budget = 40;
  InstructFlowMethod method(options);
  const auto instance = StackedInstance(/*covered=*/true);
  EpisodeSpec spec{instance.get(), 7, "fixture:collision_repair"};
  int calls = 0;
  MethodServices services{&provider, &Runtime(), nullptr,
                          [&calls](std::string_view feedback, int round) {
                            ++calls;
                            std::string text(feedback);
                            for (auto at = text.find("object_"); at != std::string::npos;
                                 at = text.find("object_", at)) {
                              text.replace(at, 7, "thing_");
                            }
                            return fmt::format("PERTURBED(round {}) {}", round, text);
                          }};
  auto outcome = method.RunEpisode(spec, services);
  ASSERT_TRUE(outcome) << outcome.error().ToString();
  EXPECT_EQ(calls, outcome->feedback_rounds);  // once per failing round
  bool seen = false;
  for (const auto& call : provider.calls()) {
    if (call.role != "constraints") continue;
    for (const auto& m : call.messages)
      seen |= m.text.find("PERTURBED(round 0)") != std::string::npos;
  }
  EXPECT_TRUE(seen) << "the constraint generator never read the perturbed feedback";
  const Json& r0 = outcome->record["rounds"][0];
  EXPECT_THAT(r0["feedback_shown"].get<std::string>(), HasSubstr("PERTURBED(round 0)"));
  EXPECT_THAT(r0["check"]["feedback"].get<std::string>(), Not(HasSubstr("PERTURBED")));
  // The diagnostics are perturbed with the feedback (the same wrong ids), never left true.
  ASSERT_THAT(r0["diagnostics"].get<std::string>(), HasSubstr("object_"));
  EXPECT_THAT(r0["diagnostics_shown"].get<std::string>(), Not(HasSubstr("object_")));
  EXPECT_THAT(r0["diagnostics_shown"].get<std::string>(), HasSubstr("thing_"));
}

// A sandbox worker that cannot start is infrastructure, not the program's fault: the episode
// returns an error instead of feeding it back, and no constraint call is made.
TEST(InstructFlowLoop, WorkerStartFailureIsAnErrorNotFeedback) {
  auto loaded =
      testing::ScriptedProvider::Load(testing::FixturePath("success_round0.fixture.jsonl"));
  ASSERT_TRUE(loaded) << loaded.error().ToString();
  testing::ScriptedProvider provider(std::move(*loaded));
  program::RuntimeOptions broken = TestRuntimeOptions();
  broken.worker = "/nonexistent/instructflow-worker";
  broken.start = program::WorkerStart::kExec;
  program::ProgramRuntime runtime(broken);
  InstructFlowMethod method(InstructFlowOptions{.budget = 40});
  const auto instance = StackedInstance(/*covered=*/false);
  EpisodeSpec spec{instance.get(), 7, "fixture:success_round0"};
  MethodServices services{&provider, &runtime, nullptr, {}};
  auto outcome = method.RunEpisode(spec, services);
  ASSERT_FALSE(outcome) << "expected an infrastructure error, got status " << outcome->status;
  EXPECT_THAT(outcome.error().ToString(), HasSubstr("sandbox worker"));
  EXPECT_EQ(Roles(provider), (std::vector<std::string>{"planner", "codegen"}));
}

// A provider that thinks for `delay` before answering the calls of one role.
class SlowRoleProvider final : public llm::Provider {
 public:
  SlowRoleProvider(llm::Provider& inner, std::string role, std::chrono::milliseconds delay)
      : inner_(inner), role_(std::move(role)), delay_(delay) {}
  Result<llm::ChatResponse> Chat(const std::vector<llm::Message>& messages,
                                 const llm::ChatOptions& options) override {
    if (options.role == role_) std::this_thread::sleep_for(delay_);
    return inner_.Chat(messages, options);
  }
  std::string Model() const override { return inner_.Model(); }
  std::string Describe() const override { return "slow:" + inner_.Describe(); }

 private:
  llm::Provider& inner_;
  std::string role_;
  std::chrono::milliseconds delay_;
};

// The repair round starts although the model answered the constraint call long after the spare
// worker for the next program was spawned: longer than the whole start timeout.
TEST(InstructFlowLoop, RepairRoundStartsWhenTheModelIsSlowerThanTheWorkerStartTimeout) {
  auto loaded =
      testing::ScriptedProvider::Load(testing::FixturePath("collision_repair.fixture.jsonl"));
  ASSERT_TRUE(loaded) << loaded.error().ToString();
  testing::ScriptedProvider scripted(std::move(*loaded));
  // A start timeout long enough for a first start on a loaded machine, and a model slower.
  SlowRoleProvider provider(scripted, "constraints", std::chrono::milliseconds(6'000));
  program::RuntimeOptions options = TestRuntimeOptions();
  options.limits.start_timeout = std::chrono::milliseconds(5'000);
  program::ProgramRuntime runtime(options);
  InstructFlowMethod method(InstructFlowOptions{.budget = 40});
  const auto instance = StackedInstance(/*covered=*/true);
  EpisodeSpec spec{instance.get(), 7, "fixture:collision_repair"};
  MethodServices services{&provider, &runtime, nullptr, {}};
  auto outcome = method.RunEpisode(spec, services);
  ASSERT_TRUE(outcome) << outcome.error().ToString();
  EXPECT_TRUE(outcome->success) << outcome->reason;
  EXPECT_EQ(outcome->feedback_rounds, 1);
  EXPECT_EQ(Roles(scripted),
            (std::vector<std::string>{"planner", "codegen", "constraints", "planner", "codegen"}));
}

TEST(InstructFlowLoop, RecordHasTheDocumentedFields) {
  auto e = RunFixture("collision_repair.fixture.jsonl", /*covered=*/true);
  const Json& r = e.outcome.record;
  EXPECT_EQ(r["schema"], std::string(kEpisodeSchema));
  EXPECT_EQ(r["method"], "instructflow");
  EXPECT_EQ(r["task"], "unstack");
  EXPECT_EQ(r["seed"], 7);
  EXPECT_EQ(r["exchanges"].size(), 5u);
  for (const auto& x : r["exchanges"]) {
    EXPECT_FALSE(x["messages"].empty());
    EXPECT_FALSE(x["reply"].get<std::string>().empty());
  }
  for (const auto& round : r["rounds"]) {
    EXPECT_TRUE(round["graph"]["dot"].get<std::string>().starts_with("digraph"));
    EXPECT_TRUE(round["check"]["ccsp"].contains("statistics"));
    EXPECT_TRUE(round["timings"].contains("check_seconds"));
  }
  EXPECT_TRUE(r["rounds"][1]["program"]["diff"].contains("unified"));
  // A record missing a field is reported.
  Json broken = r;
  broken["rounds"][1].erase("program");
  broken.erase("tokens");
  const auto missing = MissingRecordFields(broken);
  EXPECT_THAT(missing, ::testing::Contains("tokens"));
  EXPECT_THAT(missing, ::testing::Contains("rounds[1].program"));
}

// What `run --llm-record` writes, `demo` (strict replay) serves: the replayed episode sends
// exactly the recorded requests and ends the same way.
TEST(InstructFlowLoop, RecordedTranscriptReplaysToTheSameOutcome) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("ifl_loop_transcript_" + std::to_string(::getpid()) + ".jsonl");
  std::filesystem::remove(path);
  auto recorded = RunFixture("collision_repair.fixture.jsonl", /*covered=*/true, 5, path);
  ASSERT_TRUE(recorded.outcome.success);
  auto replay = llm::ReplayProvider::Open(path, /*strict=*/true);
  ASSERT_TRUE(replay) << replay.error().ToString();
  EXPECT_EQ((*replay)->size(), 5u);
  auto replayed = RunWith(**replay, /*covered=*/true, 5);
  ASSERT_TRUE(replayed) << replayed.error().ToString();
  EXPECT_TRUE(replayed->success) << replayed->reason;
  EXPECT_EQ(replayed->feedback_rounds, recorded.outcome.feedback_rounds);
  EXPECT_EQ(replayed->record["rounds"][1]["program"]["code"],
            recorded.outcome.record["rounds"][1]["program"]["code"]);
  EXPECT_EQ(replayed->record["rounds"][0]["check"]["ccsp"]["modes"],
            recorded.outcome.record["rounds"][0]["check"]["ccsp"]["modes"]);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace ifl::methods
