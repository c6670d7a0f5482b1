#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "graph/graph_builder.h"
#include "graph/graph_diff.h"
#include "graph/graph_dot.h"
#include "graph/node_type.h"

namespace ifl::graph {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

NodeSpec Reasoning(std::string id, std::string type, std::vector<std::string> inputs,
                   std::string output) {
  NodeSpec spec;
  spec.id = std::move(id);
  spec.type = std::move(type);
  spec.inputs = std::move(inputs);
  spec.output = std::move(output);
  return spec;
}

InstructionGraph Round0() {
  GraphBuilder b;
  b.AddAction("n1", "Pick object_4");
  b.AddAction("n2", "Place object_4 in the green bowl", {"goal", "initial_state", "n1"});
  auto built = b.Build();
  EXPECT_TRUE(built) << built.error().ToString();
  return built->graph;
}

InstructionGraph Round1() {
  GraphBuilder b;
  b.Add(Reasoning("n1", "spatial_relation_reasoning_node", {"initial_state"},
                  "object_5 on object_4; object_6 on object_5"));
  b.Add(Reasoning("n2", "plan_logic_reasoning_node", {"goal", "n1", "symbolic_constraint"},
                  "object_6, object_5, then object_4"));
  b.AddAction("n3", "Move object_6 to a free spot", {"goal", "n2"});
  b.AddAction("n4", "Move object_5 to a free spot", {"goal", "n2"});
  b.AddAction("n5", "Pick object_4", {"goal", "initial_state"});
  b.AddAction("n6", "Place object_4 in the green bowl", {"goal", "initial_state", "n5"});
  auto built = b.Build();
  EXPECT_TRUE(built) << built.error().ToString();
  return built->graph;
}

TEST(NodeTypeTest, RegistryCoversTheSixTypesWithThePaperSchema) {
  ASSERT_EQ(NodeTypes().size(), 6u);
  EXPECT_EQ(ToString(NodeType::kObjectDensity), "object_density_analysis_node");
  EXPECT_EQ(Info(NodeType::kObjectSelection).output, "manipulated_objects");
  EXPECT_THAT(std::vector<std::string_view>(Info(NodeType::kPlanLogic).inputs.begin(),
                                            Info(NodeType::kPlanLogic).inputs.end()),
              ElementsAre("goal", "manipulated_objects", "symbolic_constraint"));
  for (const NodeTypeInfo& info : NodeTypes()) {
    auto exact = ResolveNodeType(info.name);
    ASSERT_TRUE(exact);
    EXPECT_TRUE(exact->exact);
    EXPECT_EQ(exact->type, info.type);
  }
}

TEST(NodeTypeTest, ResolvesNearMissesAndRejectsOthers) {
  struct Case {
    const char* written;
    NodeType type;
  };
  for (const Case& c : {Case{"sptial_relation_reasoning_node", NodeType::kSpatialRelation},
                        Case{"Parameter_range_adjustment_node", NodeType::kParameterRange},
                        Case{"parameter_range_reasoning_node", NodeType::kParameterRange},
                        Case{"object-selection", NodeType::kObjectSelection},
                        Case{"plan_logic_reasonning_node", NodeType::kPlanLogic},
                        Case{"ACTION", NodeType::kAction}}) {
    auto m = ResolveNodeType(c.written);
    ASSERT_TRUE(m) << c.written;
    EXPECT_FALSE(m->exact) << c.written;
    EXPECT_EQ(m->type, c.type) << c.written;
  }
  EXPECT_FALSE(ResolveNodeType("teleport_node"));
  EXPECT_FALSE(ResolveNodeType(""));
  EXPECT_FALSE(ResolveNodeType("object_node"));
}

TEST(NodeTypeTest, PromptTextIsGeneratedFromTheRegistry) {
  const std::string all = RenderNodeTypesForPrompt();
  for (const NodeTypeInfo& info : NodeTypes()) {
    EXPECT_THAT(all, HasSubstr(fmt::format("\"type\": \"{}\"", info.name)));
    EXPECT_THAT(all, HasSubstr(std::string(info.description)));
  }
  EXPECT_THAT(all, HasSubstr("\"inputs\": [\"goal\", \"manipulated_objects\", "
                             "\"symbolic_constraint\"], \"output\": <execution_order>"));
  const std::string planning_only = RenderNodeTypesForPrompt(/*reasoning=*/false);
  EXPECT_THAT(planning_only, HasSubstr("\"type\": \"action\""));
  EXPECT_THAT(planning_only, ::testing::Not(HasSubstr("spatial_relation_reasoning_node")));
}

TEST(GraphDotTest, ContainsEveryNodeAndEdge) {
  const InstructionGraph g = Round1();
  const std::string dot = ToDot(g);
  EXPECT_TRUE(dot.starts_with("digraph instruction_graph {"));
  for (const Node& n : g.nodes()) EXPECT_THAT(dot, HasSubstr("\"" + n.id + "\" ["));
  const auto edges = g.Edges();
  EXPECT_EQ(edges.size(), 13u);
  for (const Edge& e : edges) {
    EXPECT_THAT(dot, HasSubstr(fmt::format("\"{}\" -> \"{}\"", e.from, e.to)));
  }
  EXPECT_THAT(dot, HasSubstr("\"goal\" [shape=note"));
  EXPECT_THAT(dot, HasSubstr("\"n5\" -> \"n6\" [style=dotted"));  // plan order
}

TEST(GraphDotTest, EscapesAndShortensLabels) {
  GraphBuilder b;
  b.AddAction("n1", "Say \"hi\" \\ then move " + std::string(100, 'x'));
  const std::string dot = ToDot(b.Build()->graph, {.max_label_chars = 20});
  EXPECT_THAT(dot, HasSubstr("Say \\\"hi\\\" \\\\ then move..."));
}

TEST(GraphDiffTest, DetectsAddedChangedAndRemovedNodes) {
  const GraphDiff diff = Diff(Round0(), Round1());
  // n1/n2 of round 0 survive as n5/n6 (renumbered; n6's input follows n5)
  std::vector<std::string> added;
  for (const Node& n : diff.added) added.push_back(n.id);
  EXPECT_THAT(added, ElementsAre("n1", "n2", "n3", "n4"));
  EXPECT_TRUE(diff.removed.empty());
  ASSERT_EQ(diff.changed.size(), 2u);
  EXPECT_EQ(diff.changed[0].before.id, "n1");
  EXPECT_EQ(diff.changed[0].after.id, "n5");
  EXPECT_THAT(diff.changed[0].fields, ElementsAre("id"));
  EXPECT_THAT(diff.changed[1].fields, ElementsAre("id", "inputs"));
  EXPECT_TRUE(diff.plan_order_changed);
  EXPECT_THAT(diff.rewritten_subgoals, ElementsAre(1, 2));  // the two new moves
  const std::string text = diff.ToText();
  EXPECT_THAT(text, HasSubstr("+ n1 spatial_relation_reasoning_node: object_5 on object_4"));
  EXPECT_THAT(text, HasSubstr("+ n3 action: Move object_6 to a free spot"));
  EXPECT_THAT(text, HasSubstr("~ n5 (was n1) action: renumbered"));
  EXPECT_THAT(text, HasSubstr("~ n6 (was n2) action: inputs [goal, initial_state, n1] -> [goal, "
                              "initial_state, n5]"));
  EXPECT_THAT(text, HasSubstr("plan order: [n1, n2] -> [n3, n4, n5, n6]"));
}

TEST(GraphDiffTest, ReportsSubgoalRewritesAndRemovals) {
  GraphBuilder b;
  b.AddAction("n1", "Pick object_4 from the top");
  const GraphDiff diff = Diff(Round0(), b.Build()->graph);
  ASSERT_EQ(diff.changed.size(), 1u);
  EXPECT_THAT(diff.changed[0].fields, ElementsAre("subgoal"));
  ASSERT_EQ(diff.removed.size(), 1u);
  EXPECT_EQ(diff.removed[0].id, "n2");
  EXPECT_THAT(diff.rewritten_subgoals, ElementsAre(1));
  EXPECT_THAT(diff.ToText(),
              HasSubstr("~ n1 action: subgoal \"Pick object_4\" -> \"Pick object_4 from the "
                        "top\""));
  EXPECT_THAT(diff.ToText(), HasSubstr("- n2 action: Place object_4 in the green bowl"));
}

TEST(GraphDiffTest, IdenticalGraphsHaveNoChanges) {
  const GraphDiff diff = Diff(Round1(), Round1());
  EXPECT_TRUE(diff.empty());
  EXPECT_FALSE(diff.plan_order_changed);
  EXPECT_TRUE(diff.rewritten_subgoals.empty());
  EXPECT_EQ(diff.ToText(), "no changes\n");
}

TEST(GraphBuilderTest, WarnsWhenAReasoningNodeSkipsASourceOfItsType) {
  GraphBuilder b;
  b.Add(Reasoning("n1", "parameter_range_adjustment_node", {"goal"}, "Narrow offset_x"));
  b.AddAction("n2", "Place the top block", {"goal", "n1"});
  auto built = b.Build();
  ASSERT_TRUE(built) << built.error().ToString();
  ASSERT_EQ(built->warnings.size(), 1u);
  EXPECT_EQ(built->warnings[0].ToString(),
            "nodes[0] (node n1): warning: a parameter_range_adjustment_node normally reads "
            "\"symbolic_constraint\", which is not among its inputs");
}

TEST(GraphBuilderTest, ProgrammaticBuildReportsEveryError) {
  GraphBuilder b;
  b.AddAction("n1", "a");
  b.AddAction("n1", "");
  b.Add(Reasoning("n2", "nonsense", {"goal"}, "x"));
  const auto diagnostics = b.Validate();
  std::vector<std::string> texts;
  for (const Diagnostic& d : diagnostics) texts.push_back(d.ToString());
  EXPECT_THAT(texts, ElementsAre(HasSubstr("nodes[1] (node n1): duplicate id"),
                                 HasSubstr("nodes[1] (node n1): missing \"output\""),
                                 HasSubstr("nodes[2] (node n2): unknown node type \"nonsense\"")));
  auto built = b.Build();
  ASSERT_FALSE(built);
  EXPECT_THAT(built.error().message, HasSubstr("instruction graph has 3 errors:\n- nodes[1]"));
}

}  // namespace
}  // namespace ifl::graph
