// A two-round episode record for the report tests (round 0 infeasible with CCSP modes and a
// constraint, round 1 repaired: graph diff, program diff, execution, goal met) and pictures.
#pragma once

#include <string>

#include "core/json.h"
#include "llm/message.h"
#include "render/image.h"
#include "report/episode_html.h"

namespace ifl::report::testing_fixture {

inline constexpr const char* kDot0 =
    "digraph instruction_graph {\n  \"goal\" [shape=note, label=\"goal\"];\n"
    "  \"n1\" [shape=box, label=\"n1: action\\nPick the red block\"];\n"
    "  \"n2\" [shape=box, label=\"n2: action\\nPlace it on the blue block\"];\n"
    "  \"goal\" -> \"n1\";\n  \"n1\" -> \"n2\";\n}\n";
inline constexpr const char* kDot1 =
    "digraph instruction_graph {\n  \"goal\" [shape=note, label=\"goal\"];\n"
    "  \"n5\" [shape=ellipse, style=filled, fillcolor=\"#fff2cc\", label=\"n5: spatial relation "
    "reasoning\\nclear: object_1\"];\n"
    "  \"n1\" [shape=box, label=\"n1: action\\nPick the red block\"];\n"
    "  \"n2\" [shape=box, label=\"n2: action\\nPlace it centred on the blue block\"];\n"
    "  \"goal\" -> \"n5\";\n  \"n5\" -> \"n1\";\n  \"n1\" -> \"n2\";\n}\n";

inline Json Record() {
  Json modes = Json::array(
      {{{"text", "Step 1, Action place, Violation: Unstable placement"}, {"count", 700}},
       {{"text",
         "Step 1, Action place, Violation: [Twin] Collision detected "
         "between object_1 object held object"},
        {"count", 300}}});
  Json numeric = {{"count", 1000}, {"min", 0.0},  {"q25", 0.01}, {"q50", 0.02},
                  {"q75", 0.03},   {"max", 0.04}, {"mean", 0.02}};
  Json round0 = {
      {"round", 0},
      {"graph",
       {{"dot", kDot0},
        {"diff", nullptr},
        {"subgoals", Json::array({{{"k", 1}, {"node", "n1"}, {"text", "Pick the red block"}}})}}},
      {"program", {{"code", "def gen_plan(initial, dz):\n    return []\n"}}},
      {"check",
       {{"outcome", "infeasible"},
        {"ccsp",
         {{"feasible", false},
          {"samples_used", 1000},
          {"budget", 1000},
          {"modes", modes},
          {"statistics",
           {{"violating", 1000},
            {"parameters", Json::array({{{"name", "dz"},
                                         {"type", "numeric"},
                                         {"failing", {{"count", 1000}, {"numeric", numeric}}},
                                         {"passing", {{"count", 0}}}}})}}},
          {"timing", {{"total_seconds", 1.5}}}}},
        {"execution", nullptr},
        {"goal", nullptr},
        {"feedback", "Step 1, Action place, Violation: Unstable placement (700 samples)"}}},
      {"diagnostics", "Failing step 1: place([0.1, -0.5, 0.06])"},
      {"constraint",
       {{"printed", "Offset(object_0, object_1) ∈ [0, 0.005]"},
        {"diagnosis", "The block lands off the edge of the one below."},
        {"atoms", Json::array({{{"atom", "Offset(object_0, object_1) ∈ [0, 0.005]"},
                                {"category", "geometric parameter"}}})}}},
      {"timings", {{"planner_seconds", 0.5}, {"check_seconds", 1.6}}}};
  Json round1 = {
      {"round", 1},
      {"graph",
       {{"dot", kDot1},
        {"diff",
         {{"added", Json::array({{{"id", "n5"}, {"type", "spatial_relation_reasoning_node"}}})},
          {"changed", Json::array({{{"before", "n2"}, {"after", "n2"}, {"fields", {"subgoal"}}}})},
          {"removed", Json::array()},
          {"rewritten_subgoals", {2}}}}}},
      {"program",
       {{"code", "def gen_plan(initial):\n    return [pick(), place()]\n"},
        {"diff",
         {{"lines_added", 1},
          {"lines_removed", 1},
          {"lines_changed", 2},
          {"blocks_changed", {2}},
          {"unified", "- def gen_plan(initial, dz):\n+ def gen_plan(initial):\n      return"}}},
        {"requested_blocks", {2}}}},
      {"check",
       {{"outcome", "success"},
        {"ccsp",
         {{"feasible", true}, {"samples_used", 1}, {"budget", 1000}, {"solution_index", 0}}},
        {"execution",
         {{"plan", Json::array({{{"name", "pick"}, {"params", {0.1, -0.5, 0.02}}},
                                {{"name", "place"}, {"params", {0.0, -0.6, 0.06}}}})},
          {"step_violations", Json::array({Json::array(), Json::array()})},
          {"final_state", {{"objects", Json::array()}, {"held", nullptr}}}}},
        {"goal",
         {{"met", true}, {"reason", "object_0 sits on object_1"}, {"judged_by", "check"}}}}}};
  return {
      {"schema", "instructflow.episode/1"},
      {"method", "instructflow"},
      {"task", "tower"},
      {"domain", "blocks"},
      {"seed", 4},
      {"goal", "Stack the red block on the <blue> one & stop"},
      {"rounds", Json::array({round0, round1})},
      {"exchanges",
       Json::array({{{"role", "planner"},
                     {"purpose", "construct"},
                     {"round", 0},
                     {"messages", Json::array({{{"role", "user"}, {"content", "Plan <this>"}}})},
                     {"reply", "```json\n[]\n```"},
                     {"latency_ms", 1200}},
                    {{"role", "planner"},
                     {"purpose", "revise"},
                     {"round", 1},
                     {"messages", Json::array()},
                     {"reply", "ok"},
                     {"latency_ms", 800}}})},
      {"result",
       {{"success", true},
        {"status", "success"},
        {"feedback_rounds", 1},
        {"reason", "goal met in round 1"}}}};
}

inline Json TwoRoundRecord() { return Record(); }

// A real PNG (a red square on grey) as the scene picture.
inline EpisodeImages Pictures() {
  render::Image image{64, 48, std::vector<std::uint8_t>(64 * 48 * 3, 128)};
  for (int y = 8; y < 40; ++y) {
    for (int x = 16; x < 48; ++x) {
      const std::size_t i = (std::size_t(y) * 64 + std::size_t(x)) * 3;
      image.rgb[i] = 230;
      image.rgb[i + 1] = 10;
      image.rgb[i + 2] = 10;
    }
  }
  EpisodeImages images;
  images.scene.push_back(
      {"Before round 0, front view", llm::EncodeBase64(*render::EncodePng(image))});
  return images;
}

}  // namespace ifl::report::testing_fixture
