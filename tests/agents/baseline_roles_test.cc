// The baselines' model roles with hand-written replies (not model output): LLM³'s action-list
// parser (values, poses, constant arithmetic, located errors), the cumulative chat of PRoC3S
// and LLM³ (history, re-ask kept in it), CaP's one-function contract, and the no-planner code
// generator's prompts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "agents/action_list.h"
#include "agents/action_list_writer.h"
#include "agents/direct_code_generator.h"
#include "agents/policy_writer.h"
#include "agents/program_writer.h"
#include "scripted_provider.h"

namespace ifl::agents {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(ActionList, ParsesLiteralActionsWithArithmeticAndComments) {
  auto plan = ParseActionList(R"(# unstack first
gen_plan = [
    Action("pick", [0.1, -0.5, 0.10]),   # top block
    Action('place', [0.2, -0.4 + 0.0, 0.04 / 2]),
    Action(name="pick", params=(1e-1, -.5, 2 * 0.01 + 0.04,)),
]
)");
  ASSERT_TRUE(plan) << plan.error().ToString();
  ASSERT_EQ(plan->size(), 3u);
  EXPECT_EQ((*plan)[0].name, "pick");
  EXPECT_EQ((*plan)[1].name, "place");
  ASSERT_EQ((*plan)[1].params.size(), 3u);
  EXPECT_DOUBLE_EQ(std::get<double>((*plan)[1].params[1]), -0.4);
  EXPECT_DOUBLE_EQ(std::get<double>((*plan)[1].params[2]), 0.02);
  EXPECT_DOUBLE_EQ(std::get<double>((*plan)[2].params[0]), 0.1);
  EXPECT_DOUBLE_EQ(std::get<double>((*plan)[2].params[2]), 0.06);
}

TEST(ActionList, ParsesNamesAndPoses) {
  auto plan = ParseActionList(
      "gen_plan = [Action(\"pick\", [\"banana\", RavenGrasp(0, 0.01, 0.005, math.pi, 0, -pi/2)]),\n"
      "            Action(\"place\", [\"banana\", RavenGrasp(), RavenPose(x=0.1, y=-0.5, z=0.02, "
      "yaw=np.pi)])]");
  ASSERT_TRUE(plan) << plan.error().ToString();
  ASSERT_EQ(plan->size(), 2u);
  EXPECT_EQ(std::get<std::string>((*plan)[0].params[0]), "banana");
  const Pose& grasp = std::get<Pose>((*plan)[0].params[1]);
  EXPECT_NEAR(grasp.position.y(), 0.01, 1e-12);
  const Pose& target = std::get<Pose>((*plan)[1].params[2]);
  EXPECT_NEAR(target.position.x(), 0.1, 1e-12);
  EXPECT_NEAR(target.position.z(), 0.02, 1e-12);
  EXPECT_EQ(plan->front(), (Action{"pick", {std::string("banana"), grasp}}));
}

TEST(ActionList, EmptyListParses) {
  auto plan = ParseActionList("gen_plan = []\n");
  ASSERT_TRUE(plan) << plan.error().ToString();
  EXPECT_TRUE(plan->empty());
}

struct BadCase {
  const char* code;
  const char* where;
  const char* message;
};

TEST(ActionList, ErrorsAreLocated) {
  const BadCase cases[] = {
      {"gen_plan = [\n  Action(\"pick\", [x, -0.5, 0.02])]", "code line 2, column 19",
       "`x` is a name"},
      {"plan = [Action(\"pick\", [0, 0, 0])]", "code line 1, column 1", "gen_plan = [...]"},
      {"gen_plan = [Action(\"pick\", [0, 0, 0]) Action(\"place\", [0, 0, 0])]",
       "code line 1, column 39", "expected `,` or `]`"},
      {"gen_plan = [Action(pick, [0, 0, 0])]", "code line 1, column 20", "string literal"},
      {"gen_plan = [Action(\"pick\", [0, 0, 0])]\nprint(gen_plan)", "code line 2, column 1",
       "only the assignment"},
      {"def gen_plan(initial):\n    return []", "code line 1, column 1", "gen_plan = [...]"},
      {"gen_plan = [Action(\"pick\", [0.1, 0, 1/0])]", "code line 1, column 38",
       "division by zero"},
      {"gen_plan = [Action(\"pick\", [0.1, 0, 0.02]", "code line 1, column 42", "expected `,`"},
      {"gen_plan = [Action(\"pick\", [RavenPose(q=1)])]", "code line 1, column 39", "no field `q`"},
      {"gen_plan = [Action(\"pick\")]", "code line 1, column 26", "parameter list"},
      {"gen_plan = [Action(\"pick\", [\"a])]", "code line 1, column 29", "unterminated string"},
  };
  for (const auto& c : cases) {
    auto plan = ParseActionList(c.code);
    ASSERT_FALSE(plan) << c.code;
    EXPECT_EQ(plan.error().code, ErrorCode::kParse);
    EXPECT_EQ(plan.error().where, c.where) << c.code << "\n" << plan.error().ToString();
    EXPECT_THAT(plan.error().message, HasSubstr(c.message)) << c.code;
  }
}

TEST(ActionList, ReplyErrorsNameTheReplyLine) {
  auto r = ParseActionListReply(
      "Here is the plan.\n\n```python\ngen_plan = [\n    Action(\"pick\", [BLOCK_SIZE, 0, "
      "0]),\n]\n```\n");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "code line 2, column 21 (reply line 5)");
  auto none = ParseActionListReply("I would pick the block.");
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().code, ErrorCode::kParse);
}

struct BaselineRolesFixture {
  testing::ScriptedProvider provider;
  std::vector<ModelExchange> log;
  AgentContext context;
  TaskInputs inputs;
  BaselineRolesFixture() {
    context.provider = &provider;
    context.log = &log;
    inputs.goal = "Put the green block in the bowl";
    inputs.state_text = "RavenBelief({\"object_1\": ...})";
    inputs.preamble = "SYSTEM";
  }
};

constexpr const char* kProgram =
    "```python\ndef gen_plan(initial, dx):\n    return [Action(\"pick\", [dx, -0.5, 0.02])]\n\n"
    "def gen_domain(initial):\n    return {\"dx\": ContinuousSampler(-0.1, 0.1)}\n```\n";
constexpr const char* kProgram2 =
    "```python\ndef gen_plan(initial, dx):\n    return [Action(\"pick\", [dx, -0.45, 0.02])]\n\n"
    "def gen_domain(initial):\n    return {\"dx\": ContinuousSampler(-0.1, 0.1)}\n```\n";

TEST(ProgramWriter, KeepsOneChatWithFeedbackAndReasks) {
  BaselineRolesFixture f;
  f.provider.Add("proc3s", kProgram);
  // A reply without gen_domain is malformed: the protocol would reuse the old one.
  f.provider.Add("proc3s", "```python\ndef gen_plan(initial, dx):\n    return []\n```\n");
  f.provider.Add("proc3s", kProgram2);
  ProgramWriter writer(f.inputs);
  auto first = writer.Write(f.context);
  ASSERT_TRUE(first) << first.error().ToString();
  EXPECT_FALSE(first->diff);
  auto second = writer.Revise(f.context, "17 samples: Step 0, Action pick, Violation: collision");
  ASSERT_TRUE(second) << second.error().ToString();
  ASSERT_TRUE(second->diff);
  EXPECT_EQ(second->diff->lines_changed(), 2);
  // Round 1's first call saw the whole history: system, round-0 user, reply, feedback.
  const auto& calls = f.provider.calls();
  ASSERT_EQ(calls.size(), 3u);
  ASSERT_EQ(calls[1].messages.size(), 4u);
  EXPECT_EQ(calls[1].messages[0].text, "SYSTEM");
  EXPECT_THAT(calls[1].messages[1].text, HasSubstr("Put the green block in the bowl"));
  EXPECT_EQ(calls[1].messages[2].text, kProgram);
  EXPECT_THAT(calls[1].messages[3].text, HasSubstr("Step 0, Action pick, Violation: collision"));
  // The re-ask names the missing function; the history keeps it.
  ASSERT_EQ(calls[2].messages.size(), 6u);
  EXPECT_THAT(calls[2].messages[5].text, HasSubstr("gen_domain(initial)"));
  ASSERT_EQ(writer.chat().messages().size(), 7u);
  EXPECT_EQ(writer.chat().messages().back().text, kProgram2);
  ASSERT_EQ(f.log.size(), 3u);
  EXPECT_EQ(f.log[1].attempt, 1);
  EXPECT_FALSE(f.log[1].error.empty());
  EXPECT_EQ(f.log[2].attempt, 2);
  EXPECT_EQ(f.log[2].purpose, "revise");
  EXPECT_EQ(f.log[2].role, "proc3s");
}

TEST(ActionListWriter, FeedbackGoesIntoTheSameChat) {
  BaselineRolesFixture f;
  f.provider.Add("llm3", "```python\ngen_plan = [Action(\"pick\", [0.1, -0.5, 0.02])]\n```");
  f.provider.Add("llm3", "```python\ngen_plan = [Action(\"pick\", [0.1, -0.5, 0.1])]\n```");
  ActionListWriter writer(f.inputs);
  auto first = writer.Write(f.context);
  ASSERT_TRUE(first) << first.error().ToString();
  EXPECT_EQ(first->plan.size(), 1u);
  auto second = writer.Revise(
      f.context, "Step 0, Action pick, Violations: ['Collision between gripper and object_5']");
  ASSERT_TRUE(second) << second.error().ToString();
  EXPECT_DOUBLE_EQ(std::get<double>(second->plan[0].params[2]), 0.1);
  const auto& last = f.provider.calls()[1].messages;
  ASSERT_EQ(last.size(), 4u);
  EXPECT_THAT(last[3].text, HasSubstr("Violations: ['Collision between gripper and object_5']"));
  EXPECT_THAT(f.provider.calls()[0].messages[1].text, HasSubstr("gen_plan = ["));
}

TEST(ActionListWriter, UnparsableListIsReaskedWithItsLocation) {
  BaselineRolesFixture f;
  f.provider.Add("llm3", "```python\ngen_plan = [Action(\"pick\", [x, -0.5, 0.02])]\n```");
  f.provider.Add("llm3", "```python\ngen_plan = [Action(\"pick\", [0.1, -0.5, 0.02])]\n```");
  ActionListWriter writer(f.inputs);
  auto r = writer.Write(f.context);
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_THAT(f.provider.calls()[1].messages.back().text, HasSubstr("reply line 2"));
  EXPECT_THAT(f.provider.calls()[1].messages.back().text, HasSubstr("`x` is a name"));
}

TEST(PolicyWriter, OneFunctionOfTheStateOnly) {
  auto ok = ParsePolicyReply(
      "```python\ndef gen_plan(initial: RavenBelief) -> list:\n    return []\n```");
  ASSERT_TRUE(ok) << ok.error().ToString();
  EXPECT_THAT(ok->runnable_code, HasSubstr("def gen_domain(initial):\n    return {}"));
  EXPECT_TRUE(ok->runnable_code.starts_with(ok->code.substr(0, ok->code.size() - 1)));
  auto params = ParsePolicyReply("```python\ndef gen_plan(initial, dx):\n    return []\n```");
  ASSERT_FALSE(params);
  EXPECT_THAT(params.error().message, HasSubstr("takes 2 parameters"));
  auto none = ParsePolicyReply("```python\nplan = []\n```");
  ASSERT_FALSE(none);
  EXPECT_THAT(none.error().message, HasSubstr("gen_plan(initial)"));
}

TEST(PolicyWriter, OneCallWithTheGoalAndState) {
  BaselineRolesFixture f;
  f.provider.Add("cap", "```python\ndef gen_plan(initial):\n    return []\n```");
  auto r = WritePolicy(f.context, f.inputs);
  ASSERT_TRUE(r) << r.error().ToString();
  ASSERT_EQ(f.provider.calls().size(), 1u);
  const std::string& user = f.provider.calls()[0].messages[1].text;
  EXPECT_THAT(user, HasSubstr("Put the green block in the bowl"));
  EXPECT_THAT(user, HasSubstr("gen_plan(initial)"));
  EXPECT_THAT(user, HasSubstr("no `gen_domain`"));
}

TEST(DirectCodeGenerator, RepairPromptCarriesTheConstraintAndNoGraph) {
  BaselineRolesFixture f;
  f.provider.Add("codegen", kProgram);
  f.provider.Add("codegen", kProgram2);
  auto first = GenerateProgramDirect(f.context, f.inputs);
  ASSERT_TRUE(first) << first.error().ToString();
  auto repaired =
      RepairProgramFromConstraint(f.context, f.inputs, first->code,
                                  "Diagnosis: blocked.\nConstraints:\nClearOf(gripper, object_5)");
  ASSERT_TRUE(repaired) << repaired.error().ToString();
  const std::string& gen = f.provider.calls()[0].messages[1].text;
  const std::string& repair = f.provider.calls()[1].messages[1].text;
  EXPECT_THAT(gen, Not(HasSubstr("Subgoal")));
  EXPECT_THAT(repair, HasSubstr("ClearOf(gripper, object_5)"));
  EXPECT_THAT(repair, HasSubstr("ContinuousSampler(-0.1, 0.1)"));
  EXPECT_THAT(repair, Not(HasSubstr("graph")));
  EXPECT_THAT(repair, Not(HasSubstr("Subgoal")));
  ASSERT_TRUE(repaired->diff);
  EXPECT_EQ(repaired->diff->lines_changed(), 2);
}

}  // namespace
}  // namespace ifl::agents
