#include "graph/graph_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/rng.h"

namespace ifl::graph {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// A revision in the shape of the paper's Unstack case study (§4.4): reasoning nodes upstream of
// rewritten planning nodes, named outputs used as inputs, "input" and "inputs" mixed.
constexpr std::string_view kRevised = R"json([
  {"id": "n1", "type": "spatial_relation_reasoning_node", "input": ["initial_state"],
   "output": [{"from": "object_5", "to": "object_4", "relation": "on"},
              {"from": "object_6", "to": "object_5", "relation": "on"}]},
  {"id": "n2", "type": "object_selection_reasoning_node",
   "input": ["goal", "spatial_relation_graph", "symbolic_constraint"],
   "output": "manipulated_objects"},
  {"id": "n3", "type": "plan_logic_reasoning_node",
   "input": ["goal", "manipulated_objects", "symbolic_constraint"],
   "output": "Move object_6, then object_5, then pick object_4"},
  {"id": "n4", "type": "action", "inputs": ["goal", "initial_state", "n3"],
   "output": "Pick object_6 and place it on a free spot of the table"},
  {"id": "n5", "type": "action", "inputs": ["goal", "initial_state", "n3"],
   "output": "Pick object_5 and place it on a free spot of the table"},
  {"id": "n6", "type": "action", "inputs": ["goal", "n3"],
   "output": "Pick object_4 and place it in the green bowl", "note": "kept"}
])json";

BuiltGraph MustParse(std::string_view text, const BuildOptions& options = {}) {
  auto built = ParseGraphJson(text, "graph", options);
  EXPECT_TRUE(built) << built.error().ToString();
  return built ? std::move(*built) : BuiltGraph{};
}

std::string ErrorOf(std::string_view text, const BuildOptions& options = {}) {
  auto built = ParseGraphJson(text, "graph", options);
  EXPECT_FALSE(built) << "expected an error for " << text;
  return built ? std::string() : built.error().ToString();
}

TEST(GraphJsonTest, ReadsThePaperSchema) {
  const BuiltGraph built = MustParse(kRevised);
  const InstructionGraph& g = built.graph;
  EXPECT_TRUE(built.warnings.empty()) << built.warnings[0].ToString();
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g.nodes()[0].type, NodeType::kSpatialRelation);
  EXPECT_TRUE(g.nodes()[0].payload.is_array());
  EXPECT_EQ(g.nodes()[1].type, NodeType::kObjectSelection);
  // named outputs resolve to their producers
  const auto& refs = g.inputs_of(1);
  ASSERT_EQ(refs.size(), 3u);
  EXPECT_EQ(refs[1].kind, InputRef::Kind::kNode);
  EXPECT_EQ(refs[1].node, 0u);
  EXPECT_EQ(g.inputs_of(2)[1].node, 1u);  // manipulated_objects -> n2
  // plan order and subgoals
  const auto subgoals = g.Subgoals();
  ASSERT_EQ(subgoals.size(), 3u);
  EXPECT_EQ(subgoals[0].k, 1);
  EXPECT_EQ(subgoals[0].node_id, "n4");
  EXPECT_EQ(subgoals[2].text, "Pick object_4 and place it in the green bowl");
  // the reasoning context of a planning node: n3 and everything it depends on
  std::vector<std::string> context;
  for (const Node* n : g.ReasoningContext("n6")) context.push_back(n->id);
  EXPECT_THAT(context, ElementsAre("n1", "n2", "n3"));
  EXPECT_EQ(g.nodes()[5].extra["note"], "kept");
}

TEST(GraphJsonTest, RoundTripsThroughJson) {
  const InstructionGraph g = MustParse(kRevised).graph;
  const Json json = GraphToJson(g);
  auto again = GraphFromJson(json);
  ASSERT_TRUE(again) << again.error().ToString();
  EXPECT_EQ(again->graph, g);
  EXPECT_EQ(GraphToJson(again->graph), json);
  // canonical form: "inputs", output strings, no subgoal duplicate
  EXPECT_TRUE(json["nodes"][0].contains("inputs"));
  EXPECT_FALSE(json["nodes"][0].contains("input"));
  EXPECT_FALSE(json["nodes"][3].contains("subgoal"));
  // and through text
  auto from_text = ParseGraphJson(json.dump(2));
  ASSERT_TRUE(from_text);
  EXPECT_EQ(from_text->graph, g);
}

TEST(GraphJsonTest, InjectedOutputsSurviveTheRoundTrip) {
  InstructionGraph g = MustParse(kRevised).graph;
  const Json relations =
      Json::array({{{"from", "object_6"}, {"to", "object_5"}, {"relation", "on"}}});
  ASSERT_TRUE(g.SetOutput("n2", relations.dump(), relations));
  EXPECT_FALSE(g.SetOutput("n99", "x"));
  EXPECT_EQ(g.Find("n2")->payload, relations);
  // n3 read "manipulated_objects"; it still resolves to n2 by the registry's output name
  auto again = GraphFromJson(GraphToJson(g));
  ASSERT_TRUE(again) << again.error().ToString();
  EXPECT_EQ(again->graph, g);
  EXPECT_EQ(again->graph.inputs_of(2)[1].node, 1u);
}

TEST(GraphJsonTest, AcceptsNodesObjectAndSubgoalField) {
  const BuiltGraph built = MustParse(R"json({"nodes": [
      {"id": "n1", "type": "action", "inputs": ["goal", "initial_state"], "output": "o",
       "subgoal": "Pick object_1"}]})json");
  ASSERT_EQ(built.graph.size(), 1u);
  EXPECT_EQ(built.graph.nodes()[0].subgoal, "Pick object_1");
  EXPECT_EQ(GraphToJson(built.graph)["nodes"][0]["subgoal"], "Pick object_1");
  const BuiltGraph only_subgoal = MustParse(
      R"json([{"id": "n1", "type": "action", "inputs": ["goal"], "subgoal": "Pick object_1"}])json");
  EXPECT_EQ(only_subgoal.graph.nodes()[0].output, "Pick object_1");
}

TEST(GraphJsonTest, NormalisesTypoedTypeNamesWithAWarning) {
  const BuiltGraph built = MustParse(R"json([
      {"id": "n1", "type": "sptial_relation_reasoning_node", "input": ["initial_state"],
       "output": "spatial_relation_graph"},
      {"id": "n2", "type": "Parameter_range_adjustment_node", "inputs": ["goal", "symbolic_constraint"],
       "output": "Narrow the range of offset_x to [0, 0.04]"},
      {"id": "n3", "type": "Object Density Analysis", "inputs": ["state"], "output": "density"},
      {"id": "n4", "type": "action", "inputs": ["goal", "n1", "n2"], "output": "Place it"}])json");
  EXPECT_EQ(built.graph.nodes()[0].type, NodeType::kSpatialRelation);
  EXPECT_EQ(built.graph.nodes()[1].type, NodeType::kParameterRange);
  EXPECT_EQ(built.graph.nodes()[2].type, NodeType::kObjectDensity);
  ASSERT_EQ(built.warnings.size(), 4u);
  EXPECT_EQ(built.warnings[0].ToString(),
            "graph#/0 (node n1): warning: node type \"sptial_relation_reasoning_node\" read as "
            "\"spatial_relation_reasoning_node\"");
  EXPECT_THAT(built.warnings[3].ToString(), HasSubstr("input \"state\" read as \"initial_state\""));
  // the canonical spelling is written back
  EXPECT_EQ(GraphToJson(built.graph)["nodes"][0]["type"], "spatial_relation_reasoning_node");
}

TEST(GraphValidationTest, DuplicateId) {
  const std::string e = ErrorOf(R"json([
      {"id": "n1", "type": "action", "inputs": ["goal"], "output": "a"},
      {"id": "n1", "type": "action", "inputs": ["goal"], "output": "b"}])json");
  EXPECT_THAT(e, HasSubstr("graph#/1 (node n1): duplicate id \"n1\" (already used by the node at "
                           "graph#/0)"));
}

TEST(GraphValidationTest, UnknownType) {
  const std::string e = ErrorOf(R"json([
      {"id": "n1", "type": "teleport_node", "inputs": ["goal"], "output": "a"},
      {"id": "n2", "type": "action", "inputs": ["goal"], "output": "b"}])json");
  EXPECT_THAT(e, HasSubstr("graph#/0 (node n1): unknown node type \"teleport_node\"; use one of: "
                           "action, spatial_relation_reasoning_node"));
}

TEST(GraphValidationTest, DanglingInputListsWhatWouldBeValid) {
  const std::string e = ErrorOf(R"json([
      {"id": "n1", "type": "spatial_relation_reasoning_node", "inputs": ["initial_state"],
       "output": "spatial_relation_graph"},
      {"id": "n2", "type": "action", "inputs": ["goal", "n9"], "output": "b"}])json");
  EXPECT_THAT(e, HasSubstr("graph#/1/inputs/1 (node n2): input \"n9\" refers to nothing"));
  EXPECT_THAT(e, HasSubstr("earlier node (n1)"));
  EXPECT_THAT(e, HasSubstr("(spatial_relation_graph)"));
}

TEST(GraphValidationTest, ForwardReferenceIsAnErrorByDefault) {
  constexpr std::string_view kForward = R"json([
      {"id": "n1", "type": "action", "inputs": ["goal", "n2"], "output": "Pick object_4"},
      {"id": "n2", "type": "object_selection_reasoning_node", "inputs": ["goal"],
       "output": "manipulated_objects"}])json";
  const std::string e = ErrorOf(kForward);
  EXPECT_THAT(e, HasSubstr("graph#/0/inputs/1 (node n1): input \"n2\" refers to node n2 at "
                           "graph#/1, which comes later"));
  EXPECT_THAT(e, HasSubstr("list n2 before n1"));
  // allowed on request, and then ordered topologically
  const BuiltGraph built = MustParse(kForward, {.allow_forward_references = true});
  EXPECT_THAT(built.graph.TopologicalOrder(), ElementsAre(1u, 0u));
  // a forward reference by output name is located the same way
  const std::string by_name = ErrorOf(R"json([
      {"id": "n1", "type": "action", "inputs": ["manipulated_objects"], "output": "Pick"},
      {"id": "n2", "type": "object_selection_reasoning_node", "inputs": ["goal"],
       "output": "the blocks"}])json");
  EXPECT_THAT(by_name, HasSubstr("is the output of node n2"));
}

TEST(GraphValidationTest, CycleIsReportedWithItsPath) {
  const std::string e = ErrorOf(R"json([
      {"id": "n1", "type": "action", "inputs": ["goal", "n3"], "output": "a"},
      {"id": "n2", "type": "plan_logic_reasoning_node", "inputs": ["n1"], "output": "order"},
      {"id": "n3", "type": "object_selection_reasoning_node", "inputs": ["n2"], "output": "objs"}
      ])json",
                                {.allow_forward_references = true});
  EXPECT_THAT(e, HasSubstr("the inputs form a cycle: n1 -> n2 -> n3 -> n1"));
  const std::string self =
      ErrorOf(R"json([{"id": "n1", "type": "action", "inputs": ["n1"], "output": "a"}])json");
  EXPECT_THAT(self, HasSubstr("node n1 lists itself as an input"));
}

TEST(GraphValidationTest, MissingOutput) {
  const std::string e = ErrorOf(R"json([
      {"id": "n1", "type": "action", "inputs": ["goal"]},
      {"id": "n2", "type": "object_density_analysis_node", "inputs": ["initial_state"]}])json");
  EXPECT_THAT(e, HasSubstr("graph#/0 (node n1): missing \"output\": a planning (\"action\") node "
                           "needs its subgoal"));
  EXPECT_THAT(e, HasSubstr("graph#/1 (node n2): missing \"output\": a "
                           "object_density_analysis_node node produces \"object_density_map\""));
  EXPECT_THAT(e, HasSubstr("instruction graph has 2 errors"));
}

TEST(GraphValidationTest, StructuralProblemsAreLocated) {
  EXPECT_THAT(ErrorOf(R"json([{"type": "action", "inputs": ["goal"], "output": "a"}])json"),
              HasSubstr("graph#/0: missing \"id\""));
  EXPECT_THAT(ErrorOf(R"json([{"id": "n1", "type": "action", "inputs": "goal", "output": 3},
                              "n2"])json"),
              HasSubstr("graph#/1: expected a node object"));
  EXPECT_THAT(ErrorOf(R"json([{"id": "n1", "type": "action", "inputs": [3], "output": "a"}])json"),
              HasSubstr("graph#/0/inputs/0 (node n1): an input must be a string, found number"));
  EXPECT_THAT(ErrorOf(R"json([{"id": "n1", "type": "object_selection_reasoning_node",
                               "inputs": ["goal"], "output": "x"}])json"),
              HasSubstr("no planning (\"action\") nodes"));
  EXPECT_THAT(ErrorOf("[]"), HasSubstr("the graph has no nodes"));
  EXPECT_THAT(ErrorOf(R"json({"steps": []})json"), HasSubstr("expected a JSON array of nodes"));
}

TEST(GraphValidationTest, MalformedJsonIsLocatedByLineAndColumn) {
  auto built = ParseGraphJson("[\n  {\"id\": \"n1\",\n   \"type\" \"action\"}\n]", "plan.json");
  ASSERT_FALSE(built);
  EXPECT_EQ(built.error().where, "plan.json:3:18");
}

TEST(GraphReplyTest, ReadsAFencedBlock) {
  const std::string reply = std::string("Here is the graph.\n```json\n") + std::string(kRevised) +
                            "\n```\nThe subgoals are ordered top-down.";
  auto built = ParseGraphReply(reply);
  ASSERT_TRUE(built) << built.error().ToString();
  EXPECT_EQ(built->graph.size(), 6u);
}

TEST(GraphReplyTest, ReadsTheFirstBalancedValueWithoutFences) {
  auto built = ParseGraphReply(
      "Graph [draft 2]: {\"nodes\": [{\"id\": \"n1\", \"type\": \"action\", \"inputs\": "
      "[\"goal\"], \"output\": \"Pick object_1 {the red one}\"}]} -- done");
  ASSERT_TRUE(built) << built.error().ToString();
  EXPECT_EQ(built->graph.nodes()[0].subgoal, "Pick object_1 {the red one}");
}

TEST(GraphReplyTest, PrefersTheFullUpdatedGraphOverTheSelectedNodes) {
  const std::string reply =
      "Selected nodes:\n```json\n[{\"id\": \"n1\", \"type\": \"action\", \"inputs\": [\"goal\"], "
      "\"output\": \"only\"}]\n```\nUpdated graph:\n```json\n" +
      std::string(kRevised) + "\n```";
  auto built = ParseGraphReply(reply);
  ASSERT_TRUE(built) << built.error().ToString();
  EXPECT_EQ(built->graph.size(), 6u);
}

TEST(GraphReplyTest, SyntaxErrorIsLocatedInTheReply) {
  auto built = ParseGraphReply(
      "Plan:\n```json\n[{\"id\": \"n1\", \"type\": \"action\",, \"output\": \"a\"}]\n```");
  ASSERT_FALSE(built);
  EXPECT_EQ(built.error().where, "reply:3:32");
  EXPECT_THAT(built.error().message, HasSubstr("not valid JSON"));
}

// A number beyond a double in a fenced graph: nlohmann's parse() throws out_of_range for it,
// which the reply reader did not catch (found by fuzz/graph_reply's sibling scene_json).
TEST(GraphReplyTest, NumberBeyondADoubleIsAnError) {
  auto built = ParseGraphReply(
      "Plan:\n```json\n[{\"id\": \"n1\", \"type\": \"action\", \"output\": 1e400}]\n```");
  ASSERT_FALSE(built);
  EXPECT_EQ(built.error().where, "reply:3:1");
  EXPECT_THAT(built.error().message, HasSubstr("not valid JSON: number overflow"));
}

TEST(GraphReplyTest, ValidationErrorNamesTheCandidate) {
  auto built = ParseGraphReply(
      "x\n```json\n[{\"id\": \"n1\", \"type\": \"action\", \"inputs\": [\"n7\"], \"output\": "
      "\"a\"}]\n```");
  ASSERT_FALSE(built);
  EXPECT_THAT(built.error().message, HasSubstr("reply:3:1#/0/inputs/0 (node n1)"));
}

TEST(GraphReplyTest, NoGraphSaysWhatWasExpected) {
  auto built = ParseGraphReply("I will first pick the block [carefully].");
  ASSERT_FALSE(built);
  EXPECT_THAT(built.error().message, HasSubstr("no instruction graph found"));
}

// Random bytes and mutated graph replies never crash the readers.
TEST(GraphReplyTest, RandomInputsNeverCrash) {
  Rng rng(7);
  const std::string base = "```json\n" + std::string(kRevised) + "\n```";
  int accepted = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string text = base;
    const int edits = 1 + static_cast<int>(rng.UniformInt(6));
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng.UniformInt(text.size());
      switch (rng.UniformInt(3)) {
        case 0:
          text.erase(at, 1 + rng.UniformInt(8));
          break;
        case 1:
          text.insert(at, 1, "{}[]\",:n"[rng.UniformInt(8)]);
          break;
        default:
          text[at] = static_cast<char>(rng.UniformInt(256));
          break;
      }
    }
    auto built = ParseGraphReply(text);
    if (built) {
      ++accepted;
      EXPECT_EQ(GraphFromJson(GraphToJson(built->graph))->graph, built->graph);
    } else {
      EXPECT_FALSE(built.error().message.empty());
    }
  }
  EXPECT_GT(accepted, 0);
}

}  // namespace
}  // namespace ifl::graph
