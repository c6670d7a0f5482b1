#include "constraints/vocabulary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "constraints/parser.h"

namespace ifl::constraints {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

Constraint MustParse(std::string_view text) {
  auto c = ParseConstraint(text);
  EXPECT_TRUE(c) << c.error().ToString();
  return c ? *c : Constraint{};
}

TEST(VocabularyTest, LookupIgnoresCaseAndUnderscores) {
  ASSERT_NE(FindPredicate("ClearOf"), nullptr);
  EXPECT_EQ(FindPredicate("clear_of"), FindPredicate("ClearOf"));
  EXPECT_EQ(FindPredicate("CLEAROF")->category, Category::kSpatialSafety);
  EXPECT_EQ(FindPredicate("FrobnicateSafely"), nullptr);
}

TEST(VocabularyTest, NamesAreUniqueAndEveryCategoryIsPopulated) {
  std::set<std::string> keys;
  std::set<Category> seen;
  for (const PredicateInfo& info : Vocabulary()) {
    EXPECT_TRUE(keys.insert(std::string(info.name)).second) << info.name;
    EXPECT_EQ(FindPredicate(info.name), &info) << info.name;  // no two names collide
    EXPECT_FALSE(info.meaning.empty());
    seen.insert(info.category);
  }
  for (Category c : AllCategories()) EXPECT_TRUE(seen.contains(c)) << ToString(c);
}

TEST(VocabularyTest, PaperCategoryExamplesAreInTheirCategories) {
  // Appendix B.2.2's category lists
  for (auto name : {"ProximitySafe", "ClearOf", "PathClear"}) {
    EXPECT_EQ(FindPredicate(name)->category, Category::kSpatialSafety) << name;
  }
  for (auto name : {"PlacementFeasible", "Aligned", "StableOn"}) {
    EXPECT_EQ(FindPredicate(name)->category, Category::kPlacementFeasibility) << name;
  }
  for (auto name : {"Distance", "Offset", "CenterOfMass"}) {
    EXPECT_EQ(FindPredicate(name)->category, Category::kGeometricParameter) << name;
  }
  for (auto name : {"Before", "Order"}) {
    EXPECT_EQ(FindPredicate(name)->category, Category::kTemporalLogic) << name;
  }
  for (auto name : {"Reachable", "Occludes", "Graspable", "Affords"}) {
    EXPECT_EQ(FindPredicate(name)->category, Category::kAffordance) << name;
  }
}

TEST(VocabularyTest, PromptTextListsEveryPredicateUnderItsCategory) {
  const std::string text = RenderVocabularyForPrompt();
  for (const PredicateInfo& info : Vocabulary()) {
    EXPECT_THAT(text, HasSubstr(std::string(info.name) + "(")) << info.name;
  }
  EXPECT_THAT(text, HasSubstr("spatial safety:\n- ClearOf(a, b): "));
  EXPECT_THAT(text, HasSubstr("- Distance(a[, b]) (function): "));
  EXPECT_THAT(text, HasSubstr("- Order(a, b, ...): "));
  // the examples in the prompt text are themselves valid constraints
  const auto pos = text.find("Examples: ");
  ASSERT_NE(pos, std::string::npos);
  std::string examples = text.substr(pos + 10);
  EXPECT_TRUE(ParseConstraint(examples)) << examples;
}

TEST(ClassifyTest, AssignsCategoriesPerAtom) {
  const Constraint c = MustParse(
      "ClearOf(gripper, object_5) ∧ Distance(?block_bottom) ∈ [0, 0.04] ∧ offset_z > 0.03 ∧ "
      "Before(place(a), place(b)) ∧ Frobnicate(x) ∧ Graspable(?g, ?o)");
  const auto classes = Classify(c);
  ASSERT_EQ(classes.size(), 6u);
  EXPECT_EQ(classes[0].category, Category::kSpatialSafety);
  EXPECT_TRUE(classes[0].relational);
  EXPECT_EQ(classes[1].category, Category::kGeometricParameter);
  EXPECT_FALSE(classes[1].relational);
  EXPECT_EQ(classes[1].head, "Distance");
  EXPECT_EQ(classes[2].category, Category::kGeometricParameter);
  EXPECT_EQ(classes[2].head, "offset_z");
  EXPECT_EQ(classes[3].category, Category::kTemporalLogic);
  EXPECT_EQ(classes[4].category, Category::kUnknown);
  EXPECT_EQ(classes[5].category, Category::kAffordance);
  EXPECT_THAT(Categories(c),
              ElementsAre(Category::kSpatialSafety, Category::kGeometricParameter,
                          Category::kTemporalLogic, Category::kAffordance, Category::kUnknown));
}

TEST(ClassifyTest, WarnsOnArityOutsideTheHint) {
  const auto classes = Classify(MustParse("ClearOf(gripper) ∧ Order(a) ∧ On(a, b)"));
  ASSERT_TRUE(classes[0].arity_warning.has_value());
  EXPECT_THAT(*classes[0].arity_warning, HasSubstr("ClearOf takes 2 argument(s), got 1"));
  ASSERT_TRUE(classes[1].arity_warning.has_value());
  EXPECT_THAT(*classes[1].arity_warning, HasSubstr("at least 2"));
  EXPECT_FALSE(classes[2].arity_warning.has_value());
}

}  // namespace
}  // namespace ifl::constraints
