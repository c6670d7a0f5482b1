// The method conformance suite: every registered method, driven by hand-written fixture
// replies (tests/data/fixtures/methods/<method>.<scenario>.fixture.jsonl, written by
// make_method_fixtures.py; NOT model output) on the covered Unstack scene, on the live twin and
// sandbox. Each method must complete an episode with a complete record, respect the feedback
// budget, and handle and record a malformed reply, a program error, an infeasible first
// program and a feasible plan that misses the goal. Then one test per method of what sets it
// apart from the others.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/check.h"
#include "domains/task_catalog.h"
#include "llm/accounting.h"
#include "methods/episode_observer.h"
#include "methods/episode_record.h"
#include "methods/method_registry.h"
#include "scripted_provider.h"

namespace ifl::methods {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr std::uint64_t kSeed = 7;

program::ProgramRuntime& ConformanceRuntime() {
  static program::ProgramRuntime runtime([] {
    program::RuntimeOptions o;
    o.limits.start_timeout = std::chrono::milliseconds(60'000);
    o.limits.load_timeout = std::chrono::milliseconds(20'000);
    o.limits.call_timeout = std::chrono::milliseconds(4'000);
    return o;
  }());
  return runtime;
}

const domains::TaskInstance& CoveredUnstack() {
  static const std::unique_ptr<domains::TaskInstance> instance = [] {
    auto loaded = domains::LoadInstance(
        "unstack", testing::FixturePath("covered_unstack.scene.json"), domains::InstanceOptions{});
    IFL_CHECK(loaded.has_value(), "cannot load the covered Unstack scene: {}",
              loaded.error().ToString());
    return std::move(*loaded);
  }();
  return *instance;
}

bool HasFeedback(std::string_view method) { return !method.starts_with("cap"); }

struct ConformanceEpisode {
  EpisodeOutcome outcome;
  std::shared_ptr<testing::ScriptedProvider> provider;

  const Json& record() const { return outcome.record; }
  const Json& round(std::size_t i) const { return outcome.record["rounds"][i]; }
  std::vector<std::string> Roles() const {
    std::vector<std::string> out;
    for (const auto& c : provider->calls()) out.push_back(c.role);
    return out;
  }
  // Every message text of calls [first, end).
  std::string TextOfCalls(std::size_t first) const {
    std::string out;
    for (std::size_t i = first; i < provider->calls().size(); ++i) {
      for (const auto& m : provider->calls()[i].messages) out += m.text + "\n";
    }
    return out;
  }
  // The text under every prompt heading that carries a check's feedback (prompts/roles/*.md:
  // the constraint generator's "What happened:", the planner's and PRoC3S's "What the system
  // observed:", LLM^3's "The checker reported:"), up to the next blank line, in calls
  // [first, end).
  std::string FeedbackSections(std::size_t first, std::size_t end) const {
    static constexpr std::string_view kHeadings[] = {
        "What happened:\n", "What the system observed:\n", "The checker reported:\n"};
    std::string out;
    for (std::size_t i = first; i < end && i < provider->calls().size(); ++i) {
      for (const auto& m : provider->calls()[i].messages) {
        for (const std::string_view heading : kHeadings) {
          for (std::size_t at = m.text.find(heading); at != std::string::npos;
               at = m.text.find(heading, at)) {
            at += heading.size();
            const std::size_t stop = m.text.find("\n\n", at);
            out += m.text.substr(at, stop == std::string::npos ? std::string::npos : stop - at);
            out += "\n";
          }
        }
      }
    }
    return out;
  }
  // The calls made before round 0's check: every round-0 exchange except the constraint
  // generator's (which reads that check's feedback). Later calls can only know the check's
  // outcome from the feedback.
  std::size_t CallsBeforeFirstCheck() const {
    std::size_t n = 0;
    for (const auto& e : record()["exchanges"]) n += e["round"] == 0 && e["role"] != "constraints";
    return n;
  }
  std::size_t Unused() const {
    std::size_t n = 0;
    for (const char* role : {"planner", "codegen", "constraints", "proc3s", "llm3", "cap"}) {
      n += provider->Remaining(role);
    }
    return n;
  }
};

struct RunOptions {
  int max_rounds = 5;
  std::function<std::string(std::string_view, int)> perturb = {};
  double gaussian_noise = 0.25;
};
RunOptions MaxRounds(int n) {
  RunOptions o;
  o.max_rounds = n;
  return o;
}

ConformanceEpisode Play(const std::string& method, const std::string& scenario,
                        RunOptions run = {}) {
  // instructflow-guided asks the same roles the same things: it plays InstructFlow's fixtures.
  const std::string replies = method == "instructflow-guided" ? "instructflow" : method;
  const std::string fixture = "methods/" + replies + "." + scenario + ".fixture.jsonl";
  auto loaded = testing::ScriptedProvider::Load(testing::FixturePath(fixture));
  EXPECT_TRUE(loaded) << loaded.error().ToString();
  auto scripted = std::make_shared<testing::ScriptedProvider>(std::move(*loaded));
  llm::AccountedProvider provider(scripted, nullptr);
  MethodOptions options;
  options.instructflow.max_feedback_rounds = run.max_rounds;
  options.instructflow.budget = 40;
  options.gaussian_max_relative_noise = run.gaussian_noise;
  auto made = MakeMethod(method, options);
  EXPECT_TRUE(made) << made.error().ToString();
  EXPECT_EQ((*made)->Name(), method);
  EpisodeSpec spec{&CoveredUnstack(), kSeed, "fixture:" + fixture};
  MethodServices services{&provider, &ConformanceRuntime(), nullptr, run.perturb};
  auto outcome = (*made)->RunEpisode(spec, services);
  EXPECT_TRUE(outcome) << outcome.error().ToString();
  if (!outcome) return {{}, scripted};
  EXPECT_TRUE(MissingRecordFields(outcome->record).empty())
      << method << "/" << scenario << ": "
      << ::testing::PrintToString(MissingRecordFields(outcome->record));
  EXPECT_EQ(outcome->record["method"], method);
  EXPECT_EQ(outcome->record["result"]["status"], outcome->status);
  return {std::move(*outcome), scripted};
}

class Conformance : public ::testing::TestWithParam<std::string> {};

TEST_P(Conformance, CompletesAnEpisodeWithACompleteRecord) {
  const ConformanceEpisode e = Play(GetParam(), "success");
  EXPECT_TRUE(e.outcome.success) << e.outcome.reason;
  EXPECT_EQ(e.outcome.status, "success");
  EXPECT_EQ(e.outcome.feedback_rounds, 0);
  ASSERT_EQ(e.record()["rounds"].size(), 1u);
  const Json& check = e.round(0)["check"];
  EXPECT_EQ(check["outcome"], "success");
  EXPECT_TRUE(check["goal"]["met"].get<bool>());
  // The executed plan is the unstacking plan: six actions, no violation.
  EXPECT_EQ(check["execution"]["plan"].size(), 6u);
  for (const auto& step : check["execution"]["step_violations"]) EXPECT_TRUE(step.empty());
  EXPECT_FALSE(e.round(0)["program"]["code"].get<std::string>().empty());
  // Every fixture reply was used, every call is in the record with its tokens.
  EXPECT_EQ(e.Unused(), 0u);
  EXPECT_EQ(e.record()["exchanges"].size(), e.provider->calls().size());
  EXPECT_EQ(e.record()["tokens"]["total"]["calls"], e.provider->calls().size());
  EXPECT_EQ(e.record()["seed"], kSeed);
  EXPECT_EQ(e.record()["task"], "unstack");
}

TEST_P(Conformance, RespectsTheFeedbackBudget) {
  const std::string method = GetParam();
  const ConformanceEpisode e = Play(method, "budget", MaxRounds(2));
  EXPECT_FALSE(e.outcome.success);
  EXPECT_EQ(e.outcome.status, "failure");
  const int allowed = HasFeedback(method) ? 2 : 0;
  EXPECT_EQ(e.outcome.feedback_rounds, allowed);
  ASSERT_EQ(e.record()["rounds"].size(), std::size_t(allowed + 1));
  for (const auto& round : e.record()["rounds"]) EXPECT_NE(round["check"]["outcome"], "success");
  // No model call belongs to a round after the last one allowed, and none follows the last
  // check (the feedback of the final round is never sent).
  for (const auto& x : e.record()["exchanges"]) EXPECT_LE(x["round"].get<int>(), allowed);
  EXPECT_FALSE(e.record()["rounds"].back().contains("constraint"));
  if (HasFeedback(method)) {
    EXPECT_GT(e.Unused(), 0u) << "the fixture holds replies for more rounds than allowed";
  }
}

TEST_P(Conformance, InfeasibleFirstProgramIsHandledAndRecorded) {
  const std::string method = GetParam();
  const ConformanceEpisode e = Play(method, "infeasible");
  const Json& r0 = e.round(0)["check"];
  if (!HasFeedback(method)) {
    // CaP executes the plan it was given; the collision happens in execution.
    EXPECT_FALSE(e.outcome.success);
    EXPECT_EQ(e.outcome.status, "failure");
    EXPECT_EQ(r0["outcome"], "goal_not_met");
    ASSERT_FALSE(r0["execution"]["step_violations"][0].empty());
    EXPECT_EQ(r0["execution"]["step_violations"][0][0]["kind"], "collision");
    return;
  }
  EXPECT_TRUE(e.outcome.success) << e.outcome.reason;
  EXPECT_EQ(e.outcome.feedback_rounds, 1);
  EXPECT_EQ(r0["outcome"], "infeasible");
  EXPECT_THAT(r0["feedback"].get<std::string>(), HasSubstr("Step 0, Action pick"));
  EXPECT_THAT(r0["feedback"].get<std::string>(), HasSubstr("object_5"));
  EXPECT_TRUE(r0["execution"].is_null());
  // Whatever the method does with it, the check's feedback reached a later model call, in the
  // prompt section that carries feedback: every prompt's state text names object_5 as well,
  // so only the feedback line itself under that heading shows the failure was passed on.
  const std::string feedback = r0["feedback"].get<std::string>();
  const std::size_t from = feedback.find("Step 0, Action pick");
  ASSERT_NE(from, std::string::npos);
  const std::string failing_line = feedback.substr(from, feedback.find('\n', from) - from);
  EXPECT_THAT(failing_line, HasSubstr("object_5"));
  const std::size_t first = e.CallsBeforeFirstCheck();
  EXPECT_EQ(e.FeedbackSections(0, first), "") << "no call before the check carries feedback";
  EXPECT_THAT(e.FeedbackSections(first, e.provider->calls().size()), HasSubstr(failing_line));
  EXPECT_EQ(e.round(1)["check"]["outcome"], "success");
}

TEST_P(Conformance, ProgramErrorIsHandledAndRecorded) {
  const std::string method = GetParam();
  const ConformanceEpisode e = Play(method, "program_error");
  const Json& r0 = e.round(0)["check"];
  EXPECT_EQ(r0["outcome"], "program_error");
  if (method == "llm3") {
    // An action list has no program; its counterpart is an action the skills do not accept.
    EXPECT_THAT(r0["feedback"].get<std::string>(), HasSubstr("pick takes 3 numbers"));
  } else {
    EXPECT_THAT(r0["feedback"].get<std::string>(), HasSubstr("KeyError"));
    EXPECT_THAT(r0["feedback"].get<std::string>(), HasSubstr("object_44"));
  }
  if (!HasFeedback(method)) {
    EXPECT_FALSE(e.outcome.success);
    EXPECT_EQ(e.outcome.status, "failure");
    EXPECT_EQ(e.provider->calls().size(), 1u);
    return;
  }
  EXPECT_TRUE(e.outcome.success) << e.outcome.reason;
  EXPECT_THAT(e.FeedbackSections(e.CallsBeforeFirstCheck(), e.provider->calls().size()),
              HasSubstr(method == "llm3" ? "pick takes 3 numbers" : "object_44"));
}

TEST_P(Conformance, GoalMissIsFedBackOrEndsTheEpisode) {
  const std::string method = GetParam();
  const ConformanceEpisode e = Play(method, "goal_not_met");
  const Json& r0 = e.round(0)["check"];
  EXPECT_EQ(r0["outcome"], "goal_not_met");
  EXPECT_FALSE(r0["goal"]["met"].get<bool>());
  EXPECT_FALSE(r0["goal"]["reason"].get<std::string>().empty());
  if (!HasFeedback(method)) {
    EXPECT_FALSE(e.outcome.success);
    return;
  }
  // The corrected protocol: a violation-free plan that misses the goal is not a success.
  EXPECT_TRUE(e.outcome.success) << e.outcome.reason;
  EXPECT_EQ(e.outcome.feedback_rounds, 1);
  EXPECT_THAT(e.FeedbackSections(e.CallsBeforeFirstCheck(), e.provider->calls().size()),
              HasSubstr(r0["goal"]["reason"].get<std::string>()));
}

TEST_P(Conformance, MalformedReplyIsReaskedAndRecorded) {
  const ConformanceEpisode e = Play(GetParam(), "malformed");
  EXPECT_TRUE(e.outcome.success) << e.outcome.reason;
  EXPECT_EQ(e.outcome.feedback_rounds, 0);
  const Json& ex = e.record()["exchanges"];
  ASSERT_GE(ex.size(), 2u);
  EXPECT_EQ(ex[0]["attempt"], 1);
  EXPECT_FALSE(ex[0]["error"].is_null());
  EXPECT_EQ(ex[1]["attempt"], 2);
  EXPECT_TRUE(ex[1]["error"].is_null());
  EXPECT_EQ(ex[0]["role"], ex[1]["role"]);
  // The re-ask carried the diagnostics of the first reply.
  const std::string diagnostics = ex[0]["error"].get<std::string>();
  EXPECT_THAT(e.provider->calls()[1].messages.back().text,
              HasSubstr(diagnostics.substr(0, std::min<std::size_t>(40, diagnostics.size()))));
}

TEST_P(Conformance, ReplyMalformedTwiceEndsAsAgentError) {
  const ConformanceEpisode e = Play(GetParam(), "malformed_twice");
  EXPECT_FALSE(e.outcome.success);
  EXPECT_EQ(e.outcome.status, "agent_error");
  EXPECT_EQ(e.provider->calls().size(), 2u);
  ASSERT_EQ(e.record()["rounds"].size(), 1u);
  EXPECT_THAT(e.round(0)["error"].get<std::string>(), HasSubstr("unusable after one re-ask"));
  EXPECT_FALSE(e.round(0).contains("check"));
  EXPECT_EQ(e.record()["exchanges"].size(), 2u);
}

TEST_P(Conformance, FeedbackIsPerturbedBeforeTheModelSeesIt) {
  const std::string method = GetParam();
  int calls = 0;
  RunOptions options;
  options.perturb = [&calls](std::string_view text, int round) {
    ++calls;
    EXPECT_EQ(round, 0);
    // A prefix: InstructFlow perturbs its feedback and diagnostics in one call (feedback first).
    return "[perturbed feedback marker]\n" + std::string(text);
  };
  const ConformanceEpisode e = Play(method, "infeasible", options);
  if (!HasFeedback(method)) {
    EXPECT_EQ(calls, 0);
    EXPECT_THAT(e.TextOfCalls(0), Not(HasSubstr("perturbed feedback marker")));
    return;
  }
  EXPECT_EQ(calls, 1);
  EXPECT_THAT(e.TextOfCalls(e.CallsBeforeFirstCheck()), HasSubstr("[perturbed feedback marker]"));
  EXPECT_THAT(e.round(0)["feedback_shown"].get<std::string>(),
              HasSubstr("[perturbed feedback marker]"));
}

INSTANTIATE_TEST_SUITE_P(AllMethods, Conformance, ::testing::ValuesIn(MethodNames()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string name = param.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(MethodRegistry, KnowsTheEightMethods) {
  const std::vector<std::string> listed = MethodNames();
  EXPECT_EQ(listed.size(), 8u);
  const std::set<std::string> names(listed.begin(), listed.end());
  EXPECT_EQ(names.size(), 8u);
  for (const auto& name : listed) {
    auto method = MakeMethod(name, {});
    ASSERT_TRUE(method) << name;
    EXPECT_EQ((*method)->Name(), name);
  }
  // A sampler other than the method's default is part of its name (the store key).
  auto cem = MakeMethod("instructflow~sampler=cem", {});
  ASSERT_TRUE(cem) << cem.error().ToString();
  EXPECT_EQ((*cem)->Name(), "instructflow~sampler=cem");
  EXPECT_EQ(MethodKey("instructflow-guided", ccsp::StrategyKind::kGuided), "instructflow-guided");
  EXPECT_EQ(MethodKey("instructflow", ccsp::StrategyKind::kCem), "instructflow~sampler=cem");
  EXPECT_FALSE(MakeMethod("proc3s~sampler=guided", {}));
  EXPECT_FALSE(MakeMethod("instructflow~sampler=uniform", {}));
  auto unknown = MakeMethod("proc3s-nf", {});
  ASSERT_FALSE(unknown);
  EXPECT_THAT(unknown.error().message, HasSubstr("cap-gaussian"));
}

// ---------------------------------------------------------------- distinctive behaviour

TEST(Proc3s, OneChatWithTheTopModesAndTheGoalCheck) {
  const ConformanceEpisode e = Play("proc3s", "infeasible");
  ASSERT_EQ(e.Roles(), (std::vector<std::string>{"proc3s", "proc3s"}));
  const auto& second = e.provider->calls()[1].messages;
  // System, goal/state, the first program, the feedback: the whole history.
  ASSERT_EQ(second.size(), 4u);
  EXPECT_EQ(second[2].role, llm::Role::kAssistant);
  EXPECT_THAT(second[2].text, HasSubstr("def gen_domain"));
  EXPECT_THAT(second[3].text, HasSubstr("occurrences: Step 0, Action pick"));
  EXPECT_TRUE(e.round(1)["program"].contains("diff"));

  const ConformanceEpisode g = Play("proc3s", "goal_not_met");
  const std::string fed = g.provider->calls()[1].messages[3].text;
  EXPECT_THAT(fed, HasSubstr("was executed"));
  EXPECT_THAT(fed, HasSubstr("Goal check: not met"));
  EXPECT_TRUE(g.round(0)["check"]["ccsp"]["feasible"].get<bool>());
}

TEST(Llm3, GroundedPlanAndTheRawViolationList) {
  const ConformanceEpisode e = Play("llm3", "infeasible");
  ASSERT_EQ(e.Roles(), (std::vector<std::string>{"llm3", "llm3"}));
  const Json& r0 = e.round(0);
  // No sampling: one simulation of the literal plan.
  EXPECT_TRUE(r0["check"]["ccsp"].is_null());
  EXPECT_EQ(r0["check"]["twin_check"]["failing_step"], 0);
  EXPECT_EQ(r0["program"]["plan"].size(), 2u);
  const std::string fed = e.provider->calls()[1].messages.back().text;
  EXPECT_THAT(fed, HasSubstr("Step 0, Action pick, Violations: ['"));
  EXPECT_THAT(fed, Not(HasSubstr("occurrences")));
  // Every violation of the failing step is listed.
  for (const auto& v : r0["check"]["twin_check"]["violations"]) {
    EXPECT_THAT(fed, HasSubstr(v["message"].get<std::string>()));
  }
  ASSERT_EQ(e.provider->calls()[1].messages.size(), 4u);
}

TEST(Cap, OneCallNoFeedbackAndNoTwinCheck) {
  for (const char* scenario : {"success", "infeasible", "program_error", "goal_not_met"}) {
    const ConformanceEpisode e = Play("cap", scenario);
    EXPECT_EQ(e.Roles(), (std::vector<std::string>{"cap"})) << scenario;
    EXPECT_EQ(e.record()["rounds"].size(), 1u);
    EXPECT_EQ(e.record()["options"]["max_feedback_rounds"], 0);
    EXPECT_TRUE(e.round(0)["check"]["ccsp"].is_null()) << scenario;
    // The one prompt asks for gen_plan(initial) only.
    EXPECT_THAT(e.provider->calls()[0].messages[1].text, HasSubstr("no `gen_domain`"));
  }
}

TEST(CapGaussian, ResamplingRunsOnTheTwinAndFallsBackToThePlan) {
  // A feasible plan: sample 0 replays it unchanged.
  const ConformanceEpisode ok = Play("cap-gaussian", "success");
  const Json& c0 = ok.round(0)["check"]["ccsp"];
  EXPECT_EQ(c0["strategy"], "gaussian");
  EXPECT_TRUE(c0["feasible"].get<bool>());
  EXPECT_EQ(c0["solution_index"], 0);
  EXPECT_EQ(ok.round(0)["check"]["execution"]["plan"], ok.round(0)["program"]["plan"]);
  // A plan no noise can fix (the block is covered): every sample fails, the original is run.
  const ConformanceEpisode bad = Play("cap-gaussian", "infeasible");
  const Json& c1 = bad.round(0)["check"]["ccsp"];
  EXPECT_FALSE(c1["feasible"].get<bool>());
  EXPECT_EQ(c1["samples_used"], 40);
  EXPECT_EQ(bad.round(0)["check"]["execution"]["plan"], bad.round(0)["program"]["plan"]);
  EXPECT_THAT(bad.round(0)["check"]["feedback"].get<std::string>(),
              HasSubstr("none of 40 Gaussian samples"));
}

TEST(CapGaussian, NoiseRepairsANearlyFeasiblePlan) {
  // The policy puts object_6 4 mm beyond the table edge (x 0.304 > 0.3): the plan as written
  // fails the twin, small perturbations do not.
  RunOptions options;
  options.gaussian_noise = 0.02;
  const ConformanceEpisode e = Play("cap-gaussian", "nudge", options);
  const Json& c = e.round(0)["check"]["ccsp"];
  ASSERT_TRUE(c["feasible"].get<bool>()) << c.dump().substr(0, 2000);
  EXPECT_GT(c["solution_index"].get<int>(), 0);
  EXPECT_NE(e.round(0)["check"]["execution"]["plan"], e.round(0)["program"]["plan"]);
  EXPECT_TRUE(e.outcome.success) << e.outcome.reason;
}

TEST(NoPlanner, ConstraintGoesStraightIntoTheRepairPrompt) {
  const ConformanceEpisode e = Play("instructflow-no-planner", "infeasible");
  ASSERT_EQ(e.Roles(), (std::vector<std::string>{"codegen", "constraints", "codegen"}));
  const std::string repair = e.provider->calls()[2].messages[1].text;
  EXPECT_THAT(repair, HasSubstr("ClearOf(gripper, object_5)"));
  EXPECT_THAT(repair, HasSubstr("def gen_plan(initial, x_offset, y_offset)"));
  EXPECT_THAT(repair, Not(HasSubstr("graph")));
  EXPECT_THAT(repair, Not(HasSubstr("Subgoals, in order")));
  for (const auto& round : e.record()["rounds"]) EXPECT_FALSE(round.contains("graph"));
  EXPECT_TRUE(e.round(0).contains("constraint"));
  EXPECT_THAT(e.round(0)["diagnostics"].get<std::string>(), HasSubstr("object_5"));
}

TEST(NoConstraints, RawFeedbackGoesToThePlannersRevision) {
  const ConformanceEpisode e = Play("instructflow-no-constraints", "infeasible");
  ASSERT_EQ(e.Roles(), (std::vector<std::string>{"planner", "codegen", "planner", "codegen"}));
  const std::string revise = e.provider->calls()[2].messages[1].text;
  EXPECT_THAT(revise, HasSubstr("occurrences: Step 0, Action pick"));
  EXPECT_THAT(revise, HasSubstr("The current instruction graph"));
  EXPECT_THAT(revise, Not(HasSubstr("symbolic constraints inferred")));
  EXPECT_FALSE(e.round(0).contains("constraint"));
  EXPECT_FALSE(e.round(0).contains("diagnostics"));
  EXPECT_EQ(e.round(1)["graph"]["computed_nodes"], Json::array({"n3"}));
  EXPECT_FALSE(e.round(1)["graph"]["diff"]["added"].empty());
}

}  // namespace
}  // namespace ifl::methods
