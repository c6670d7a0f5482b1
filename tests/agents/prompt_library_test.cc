// Prompt templates: embedded text equals prompts/, every placeholder must have a value, and the
// shared preamble has the four parts in order.
#include "agents/prompt_library.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/json.h"
#include "domains/drawing/program_api.h"
#include "domains/drawing/turtle_state.h"

namespace ifl::agents {
namespace {

using ::testing::HasSubstr;

TEST(PromptLibrary, EmbeddedTemplatesMatchTheFilesInPrompts) {
  const auto names = PromptNames();
  ASSERT_GE(names.size(), 9u);
  for (const auto& name : names) {
    auto embedded = PromptTemplate(name);
    ASSERT_TRUE(embedded) << name;
    auto file = ReadFile("prompts/" + name + ".md");
    ASSERT_TRUE(file) << file.error().ToString();
    EXPECT_EQ(*embedded, *file) << name << " is stale: reconfigure the build";
  }
  EXPECT_FALSE(PromptTemplate("roles/nope"));
  EXPECT_THAT(PromptTemplate("roles/nope").error().message, HasSubstr("roles/planner_construct"));
}

TEST(PromptLibrary, RendersPlaceholdersAndRejectsMissingOnes) {
  auto ok =
      RenderTemplate("Goal: {{goal}}\nState: {{state}}", {{"goal", "g"}, {"state", "s"}}, "t");
  ASSERT_TRUE(ok);
  EXPECT_EQ(*ok, "Goal: g\nState: s");
  auto missing = RenderTemplate("a\nb {{goal}} {{state}}", {{"goal", "g"}}, "t");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().where, "t:2");
  EXPECT_THAT(missing.error().message, HasSubstr("{{state}}"));
  auto open = RenderTemplate("x {{goal", {{"goal", "g"}}, "t");
  ASSERT_FALSE(open);
  EXPECT_EQ(open.error().code, ErrorCode::kParse);
  // A value containing braces is not rescanned.
  auto nested = RenderTemplate("{{a}}", {{"a", "{{b}}"}}, "t");
  ASSERT_TRUE(nested);
  EXPECT_EQ(*nested, "{{b}}");
}

TEST(PromptLibrary, EveryRoleTemplateNamesOnlyDocumentedPlaceholders) {
  const PromptVars all = {
      {"task_goal", "G"},        {"initial_state", "S"},       {"subgoals", "1. x"},
      {"previous_program", "P"}, {"changed_subgoals", "1"},    {"program", "P"},
      {"failure_feedback", "F"}, {"diagnostics", "D"},         {"predicate_examples", "ClearOf"},
      {"last_graph", "[]"},      {"symbolic_constraint", "C"}, {"reasoning_note", ""},
      {"node_types", "T"}};
  for (const char* name :
       {"roles/planner_construct", "roles/planner_revise", "roles/code_generator",
        "roles/code_repair", "roles/constraint_generator", "roles/reask"}) {
    auto r = RenderPrompt(name, all);
    EXPECT_TRUE(r) << name << ": " << r.error().ToString();
    if (r) {
      EXPECT_EQ(r->find("{{"), std::string::npos) << name;
    }
  }
  EXPECT_FALSE(RenderPrompt("roles/planner_construct", {{"task_goal", "G"}}));
}

TEST(PromptLibrary, SharedPreambleHasSystemApiPrefaceAndSkillsInOrder) {
  auto p = SharedPreamble("blocks", "BLOCK_SIZE = 0.04\n");
  ASSERT_TRUE(p);
  const auto sys = p->find("planning component");
  const auto api = p->find("```python\nBLOCK_SIZE = 0.04\n```");
  const auto preface = p->find("Coordinates are metres");
  const auto skills = p->find("Action(\"pick\"");
  ASSERT_NE(sys, std::string::npos);
  ASSERT_NE(api, std::string::npos);
  ASSERT_NE(preface, std::string::npos);
  ASSERT_NE(skills, std::string::npos);
  EXPECT_LT(sys, api);
  EXPECT_LT(api, preface);
  EXPECT_LT(preface, skills);
  EXPECT_FALSE(SharedPreamble("drawing-unknown", ""));
}

// The drawing preamble: the drawing API verbatim, the canvas frame instead of the tabletop's
// metres, and the draw_line skill with what the twin checks.
TEST(PromptLibrary, DrawingPreambleHasTheCanvasFrameAndTheDrawLineSkill) {
  const domains::ProgramApi api = drawing::MakeProgramApi(drawing::TurtleState{});
  auto p = SharedPreamble("drawing", api.python_source);
  ASSERT_TRUE(p) << p.error().ToString();
  const auto sys = p->find("planning component");
  const auto source = p->find("class TurtleState");
  const auto preface = p->find("Coordinates are canvas units");
  const auto skills = p->find("- `Action(\"draw_line\", [x1, y1, x2, y2])`");
  ASSERT_NE(sys, std::string::npos);
  ASSERT_NE(source, std::string::npos);
  ASSERT_NE(preface, std::string::npos);
  ASSERT_NE(skills, std::string::npos);
  EXPECT_LT(sys, source);
  EXPECT_LT(source, preface);
  EXPECT_LT(preface, skills);
  EXPECT_THAT(*p, HasSubstr("obstacle.radius + OBSTACLE_MARGIN"));
  EXPECT_THAT(*p, HasSubstr("CANVAS_BOUNDS"));
  // The tabletop frame and skills are not shown to a drawing model (after the API listing).
  const std::string after_api = p->substr(p->rfind("```\n"));
  EXPECT_THAT(after_api, ::testing::Not(HasSubstr("metres")));
  EXPECT_THAT(after_api, ::testing::Not(HasSubstr("Action(\"pick\"")));
  // The names the skills text relies on exist in the API the model is shown.
  for (const char* name : {"CANVAS_BOUNDS", "OBSTACLE_MARGIN", "radius"}) {
    EXPECT_THAT(api.python_source, HasSubstr(name));
  }
  // The blocks preamble keeps the shared tabletop preface.
  auto blocks = SharedPreamble("blocks", "");
  ASSERT_TRUE(blocks);
  EXPECT_THAT(*blocks, HasSubstr("Coordinates are metres"));
  EXPECT_THAT(*blocks, ::testing::Not(HasSubstr("Coordinates are canvas units")));
}

TEST(PromptLibrary, YcbPreambleDescribesTheObjectNamedSkills) {
  auto p = SharedPreamble("ycb", "class RavenGrasp(RavenPose):\n    pass\n");
  ASSERT_TRUE(p) << p.error().ToString();
  EXPECT_NE(p->find("class RavenGrasp"), std::string::npos);
  EXPECT_NE(p->find("Action(\"pick\", [name, grasp])"), std::string::npos);
  EXPECT_NE(p->find("Action(\"place\", [name, grasp, pose])"), std::string::npos);
  EXPECT_NE(p->find("GraspSampler(name)"), std::string::npos);
  EXPECT_EQ(p->find("BLOCK_SIZE"), std::string::npos);
}

}  // namespace
}  // namespace ifl::agents
