// Agents with fixture replies (hand-written, served by a scripted provider): a malformed
// planner reply is re-asked once with its diagnostics; a second malformed reply is reported;
// construction rejects reasoning nodes; computed reasoning replaces the model's outputs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "agents/code_generator.h"
#include "agents/constraint_generator.h"
#include "agents/planner.h"
#include "agents/spatial_reasoning.h"
#include "graph/graph_json.h"
#include "scripted_provider.h"

namespace ifl::agents {
namespace {

using ::testing::HasSubstr;

constexpr const char* kGoodGraph = R"(Plan:
```json
[{"id": "n1", "type": "action", "inputs": ["goal", "initial_state"], "output": "Pick object_1"},
 {"id": "n2", "type": "action", "inputs": ["goal", "initial_state"], "output": "Place object_1 in object_2"}]
```)";
// n2 reads "n7", which does not exist.
constexpr const char* kBadGraph = R"(```json
[{"id": "n1", "type": "action", "inputs": ["goal"], "output": "Pick object_1"},
 {"id": "n2", "type": "action", "inputs": ["n7"], "output": "Place object_1"}]
```)";

sim::Scene TwoBlocks() {
  sim::Scene s;
  s.objects.push_back(
      {"object_1", sim::ObjectKind::kBlock, "green", {}, Pose::FromXyzRpy(0, -0.5, 0.02, 0, 0, 0)});
  s.objects.push_back(
      {"object_3", sim::ObjectKind::kBlock, "red", {}, Pose::FromXyzRpy(0, -0.5, 0.06, 0, 0, 0)});
  return s;
}

struct Fixture {
  testing::ScriptedProvider provider;
  std::vector<ModelExchange> log;
  AgentContext context;
  TaskInputs inputs;
  sim::Scene scene = TwoBlocks();
  Fixture() {
    context.provider = &provider;
    context.log = &log;
    inputs.goal = "Put the green block in the bowl";
    inputs.state_text = "RavenBelief({...})";
    inputs.preamble = "SYSTEM";
    inputs.scene = &scene;
  }
};

TEST(AgentReask, MalformedGraphIsReaskedWithItsDiagnostics) {
  Fixture f;
  f.provider.Add("planner", kBadGraph);
  f.provider.Add("planner", kGoodGraph);
  auto r = ConstructGraph(f.context, f.inputs);
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_EQ(r->graph.Subgoals().size(), 2u);
  ASSERT_EQ(f.provider.calls().size(), 2u);
  const auto& second = f.provider.calls()[1].messages;
  ASSERT_EQ(second.size(), 4u);
  EXPECT_EQ(second[2].role, llm::Role::kAssistant);
  EXPECT_EQ(second[2].text, kBadGraph);
  EXPECT_THAT(second[3].text, HasSubstr("n7"));
  EXPECT_THAT(second[3].text, HasSubstr("could not be used"));
  ASSERT_EQ(f.log.size(), 2u);
  EXPECT_EQ(f.log[0].attempt, 1);
  EXPECT_THAT(f.log[0].error, HasSubstr("n7"));
  EXPECT_EQ(f.log[1].attempt, 2);
  EXPECT_TRUE(f.log[1].error.empty());
}

TEST(AgentReask, SecondMalformedReplyIsReported) {
  Fixture f;
  f.provider.Add("planner", kBadGraph);
  f.provider.Add("planner", "I cannot produce a graph.");
  auto r = ConstructGraph(f.context, f.inputs);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::kParse);
  EXPECT_THAT(r.error().message, HasSubstr("unusable after one re-ask"));
  EXPECT_EQ(f.provider.calls().size(), 2u);
  EXPECT_EQ(f.log.size(), 2u);
}

TEST(AgentReask, ConstructionRejectsReasoningNodes) {
  Fixture f;
  f.provider.Add(
      "planner",
      R"([{"id": "n1", "type": "spatial_relation_reasoning_node", "inputs": ["initial_state"], "output": "x"},
    {"id": "n2", "type": "action", "inputs": ["goal", "n1"], "output": "Pick object_1"}])");
  f.provider.Add("planner", kGoodGraph);
  auto r = ConstructGraph(f.context, f.inputs);
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_THAT(f.log[0].error, HasSubstr("planning nodes only"));
}

TEST(AgentReask, ProviderErrorIsNotReasked) {
  Fixture f;  // no replies at all
  auto r = ConstructGraph(f.context, f.inputs);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().code, ErrorCode::kParse);
  EXPECT_EQ(f.provider.calls().size(), 1u);
}

TEST(AgentReask, RevisionGetsComputedSpatialRelations) {
  Fixture f;
  auto first = graph::ParseGraphReply(kGoodGraph);
  ASSERT_TRUE(first);
  f.provider.Add("planner", R"(```json
[{"id": "n3", "type": "spatial_relation_reasoning_node", "inputs": ["initial_state"], "output": "object_1 is alone"},
 {"id": "n4", "type": "object_density_analysis_node", "inputs": ["initial_state"], "output": {"object_density_map": {"object_1": 0.0}}},
 {"id": "n5", "type": "plan_logic_reasoning_node", "inputs": ["goal", "n3", "symbolic_constraint"], "output": "move object_3 off object_1 first"},
 {"id": "n6", "type": "action", "inputs": ["goal", "n5"], "output": "Pick object_3"},
 {"id": "n7", "type": "action", "inputs": ["goal", "n5"], "output": "Place object_3 on the table"},
 {"id": "n1", "type": "action", "inputs": ["goal", "initial_state"], "output": "Pick object_1"},
 {"id": "n2", "type": "action", "inputs": ["goal", "initial_state"], "output": "Place object_1 in object_2"}]
```)");
  auto r = ReviseGraph(f.context, f.inputs, first->graph, "ClearOf(gripper, object_3)",
                       ReasoningMode::kComputed);
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_EQ(r->computed_nodes, (std::vector<std::string>{"n3", "n4"}));
  const graph::Node* n3 = r->graph.Find("n3");
  ASSERT_NE(n3, nullptr);
  EXPECT_EQ(n3->payload, ToJson(ComputeSpatialRelations(f.scene)));
  EXPECT_EQ(n3->extra["source"], "computed");
  EXPECT_EQ(n3->extra["model_output"], "object_1 is alone");
  // The prompt told the planner the exact relations.
  EXPECT_THAT(f.provider.calls()[0].messages[1].text, HasSubstr("object_3 on object_1"));
  EXPECT_THAT(f.provider.calls()[0].messages[1].text, HasSubstr("ClearOf(gripper, object_3)"));
  // The code generator sees the subgoals with their reasoning context.
  const std::string encoded = EncodeSubgoals(r->graph);
  EXPECT_THAT(encoded, HasSubstr("1. Pick object_3\n"));
  EXPECT_THAT(encoded, HasSubstr("move object_3 off object_1 first"));
  EXPECT_THAT(encoded, HasSubstr("3. Pick object_1\n"));

  // With --reasoning llm the model's outputs stay.
  Fixture g;
  g.provider.Add("planner", f.log[0].reply);
  auto kept = ReviseGraph(g.context, g.inputs, first->graph, "C", ReasoningMode::kLlm);
  ASSERT_TRUE(kept);
  EXPECT_TRUE(kept->computed_nodes.empty());
  EXPECT_EQ(kept->graph.Find("n3")->output, "object_1 is alone");
}

TEST(AgentReask, CodeReplyWithoutGenDomainIsReasked) {
  Fixture f;
  auto g = graph::ParseGraphReply(kGoodGraph);
  ASSERT_TRUE(g);
  f.provider.Add("codegen", "```python\ndef gen_plan(initial):\n    return []\n```");
  f.provider.Add("codegen",
                 "```python\ndef gen_plan(initial, x):\n    plan = []\n    # Subgoal 1: pick\n"
                 "    # Subgoal 2: place\n    return plan\n\ndef gen_domain(initial):\n"
                 "    return {\"x\": ContinuousSampler(0, 1)}\n```");
  auto r = GenerateProgram(f.context, f.inputs, g->graph);
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_THAT(f.log[0].error, HasSubstr("gen_domain"));
  EXPECT_TRUE(r->warnings.empty());
  EXPECT_THAT(f.provider.calls()[0].messages[1].text, HasSubstr("1. Pick object_1"));
}

TEST(AgentReask, ConstraintReplyIsParsed) {
  Fixture f;
  f.provider.Add("constraints",
                 "```json\n{\"diagnosis\": \"physical: object_3 covers object_1\", "
                 "\"constraints\": [\"ClearOf(gripper, object_3)\", \"offset_z > 0.03\"]}\n```");
  auto r = InduceConstraint(f.context, f.inputs, {"code", "1 occurrences: collision", "diag"});
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_EQ(r->reply.constraint.atoms.size(), 2u);
  EXPECT_THAT(r->printed, HasSubstr("ClearOf(gripper, object_3)"));
  EXPECT_THAT(r->ForPlanner(), HasSubstr("physical: object_3 covers object_1"));
  const std::string& prompt = f.provider.calls()[0].messages[1].text;
  EXPECT_THAT(prompt, HasSubstr("1 occurrences: collision"));
  EXPECT_THAT(prompt, HasSubstr("diag"));
  EXPECT_THAT(prompt, HasSubstr("ClearOf"));
}

TEST(AgentReask, AThinkSectionIsIgnoredAndNoted) {
  Fixture f;
  // the thoughts hold a draft graph with a dangling input; the answer after them is used
  f.provider.Add("planner", std::string("<think>First draft:\n") + kBadGraph +
                                "\nNo, n7 does not exist.</think>\n" + kGoodGraph);
  auto r = ConstructGraph(f.context, f.inputs);
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_EQ(r->graph.Subgoals().size(), 2u);
  ASSERT_EQ(f.provider.calls().size(), 1u);
  bool noted = false;
  for (const auto& w : r->warnings) noted |= w.message.starts_with("ignored the reply's <think>");
  EXPECT_TRUE(noted);

  auto g = graph::ParseGraphReply(kGoodGraph);
  ASSERT_TRUE(g);
  f.provider.Add("codegen",
                 "<THINK>```python\ndef gen_plan(initial):\n    return []\n```</THINK>\n"
                 "```python\ndef gen_plan(initial, x):\n    plan = []\n    # Subgoal 1: pick\n"
                 "    # Subgoal 2: place\n    return plan\n\ndef gen_domain(initial):\n"
                 "    return {\"x\": ContinuousSampler(0, 1)}\n```");
  auto p = GenerateProgram(f.context, f.inputs, g->graph);
  ASSERT_TRUE(p) << p.error().ToString();
  EXPECT_THAT(p->code, HasSubstr("gen_plan(initial, x)"));
  ASSERT_EQ(p->warnings.size(), 1u);
  EXPECT_THAT(p->warnings[0], HasSubstr("<think> section"));
}

TEST(AgentReask, AConstraintAboutAnObjectNotInTheSceneIsReasked) {
  Fixture f;
  f.provider.Add("constraints", R"j({"SymbolicConstraint": "ClearOf(gripper, object_9)"})j");
  f.provider.Add("constraints", R"j({"SymbolicConstraint": "ClearOf(gripper, object_3)"})j");
  auto r = InduceConstraint(f.context, f.inputs, {"code", "1 occurrences: collision", "diag"});
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_EQ(r->printed, "ClearOf(gripper, object_3)");
  ASSERT_EQ(f.log.size(), 2u);
  EXPECT_THAT(f.log[0].error, HasSubstr("names object_9, which is not an object of this scene "
                                        "(its objects: object_1, object_3)"));
}

}  // namespace
}  // namespace ifl::agents
