#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "constraints/constraint_reply.h"
#include "constraints/printer.h"

namespace ifl::constraints {
namespace {

using ::testing::HasSubstr;

TEST(ConstraintReplyTest, BareJsonObject) {
  auto r = ParseConstraintReply(
      R"j({"SymbolicConstraint": "ClearOf(gripper, object_5) ∧ ClearOf(gripper, object_6)",
          "Explanation": "object_5 and object_6 sit on object_4"})j");
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_TRUE(r->from_json);
  EXPECT_EQ(r->constraint.atoms.size(), 2u);
  EXPECT_EQ(r->explanation, "object_5 and object_6 sit on object_4");
}

TEST(ConstraintReplyTest, FencedJsonSurroundedByProse) {
  auto r = ParseConstraintReply(
      "Step 1: the failing step is the place of object_4.\n"
      "```json\n{\"SymbolicConstraint\": \"Distance(?block_bottom) ∈ [0, 0.04]\", "
      "\"Explanation\": \"offset_x too wide\"}\n```\nThat is all.");
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_EQ(Print(r->constraint), "Distance(?block_bottom) ∈ [0, 0.04]");
  EXPECT_EQ(r->explanation, "offset_x too wide");
}

TEST(ConstraintReplyTest, ArrayOfConstraintsIsAConjunction) {
  auto r = ParseConstraintReply(
      R"j(Diagnosis below. {"symbolic_constraints": ["On(a, b)", "x > 1"], "diagnosis": "d"})j");
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_EQ(Print(r->constraint), "On(a, b) ∧ x > 1");
  EXPECT_EQ(r->explanation, "d");
}

TEST(ConstraintReplyTest, InvalidJsonEscapesAreReadLeniently) {
  // "\i" is not a JSON escape; a model writing LaTeX produces this
  auto r = ParseConstraintReply(
      R"j({"SymbolicConstraint": "offset_x \in [-0.02, 0.02]", "Explanation": "narrow it"})j");
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_EQ(Print(r->constraint), "offset_x ∈ [-0.02, 0.02]");
  EXPECT_EQ(r->explanation, "narrow it");
}

TEST(ConstraintReplyTest, PlainLabelledLine) {
  auto r = ParseConstraintReply(
      "The gripper hits object_5 while picking object_4.\n"
      "**Symbolic constraint:** `ClearOf(gripper, object_5)`\n");
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_FALSE(r->from_json);
  EXPECT_EQ(Print(r->constraint), "ClearOf(gripper, object_5)");
  EXPECT_THAT(r->explanation, HasSubstr("hits object_5"));
}

TEST(ConstraintReplyTest, PlainUnlabelledLineAfterProse) {
  auto r = ParseConstraintReply("Cause: physical collision.\n\nProximitySafe(?gripper, ?block)\n");
  ASSERT_TRUE(r) << r.error().ToString();
  EXPECT_EQ(Print(r->constraint), "ProximitySafe(?gripper, ?block)");
}

TEST(ConstraintReplyTest, JsonConstraintThatDoesNotParseIsLocated) {
  auto r = ParseConstraintReply(R"j({"SymbolicConstraint": "ClearOf(gripper object_5)"})j");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "SymbolicConstraint:1:17");
  EXPECT_THAT(r.error().message, HasSubstr("expected ',' or ')'"));
}

TEST(ConstraintReplyTest, LabelledLineThatDoesNotParseIsLocated) {
  auto r = ParseConstraintReply("Prose.\nConstraint: On(a, b) ∧\n");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "reply:2:23");
}

TEST(ConstraintReplyTest, NoConstraintSaysWhatWasExpected) {
  auto r = ParseConstraintReply("I could not determine the cause of the failure.");
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().message, HasSubstr("SymbolicConstraint"));
  auto wrong_type = ParseConstraintReply(R"j({"SymbolicConstraint": 3})j");
  ASSERT_FALSE(wrong_type);
  EXPECT_THAT(wrong_type.error().message, HasSubstr("must be a string"));
}

TEST(ConstraintReplyTest, AnEmptyIntervalIsAnError) {
  auto r = ParseConstraintReply(
      R"j({"SymbolicConstraint": "ClearOf(gripper, object_5) ∧ Distance(?b) ∈ [0.04, 0]"})j");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "SymbolicConstraint");
  EXPECT_THAT(r.error().message, HasSubstr("atom 2"));
  EXPECT_THAT(r.error().message, HasSubstr("empty interval [0.04, 0]"));
  EXPECT_FALSE(ParseConstraintReply("Constraint: offset_z ∈ [-0.01, -0.02]"));
  EXPECT_FALSE(ParseConstraintReply("Constraint: offset_z ∈ (0.1, 0.1]"));
  // a point interval and intervals with symbolic ends are fine
  EXPECT_TRUE(ParseConstraintReply("Constraint: offset_z ∈ [0.1, 0.1]"));
  EXPECT_TRUE(ParseConstraintReply("Constraint: offset_z ∈ [-0.02, -0.01]"));
  EXPECT_TRUE(ParseConstraintReply("Constraint: Distance(?b) ∈ [0, δ_safe]"));
}

TEST(ConstraintReplyTest, AHugeConstraintIsRefused) {
  std::string many;
  for (int i = 0; i < 5000; ++i)
    many += fmt::format("{}ClearOf(gripper, object_{})", i ? " ∧ " : "", i);
  auto huge = ParseConstraintReply(fmt::format(R"j({{"SymbolicConstraint": "{}"}})j", many));
  ASSERT_FALSE(huge);
  EXPECT_THAT(huge.error().message, HasSubstr("bytes long; at most 8192"));
  std::string seventeen;  // 65 short atoms, under the byte limit
  for (int i = 0; i < 65; ++i) seventeen += fmt::format("{}On(a{}, b)", i ? " ∧ " : "", i);
  auto atoms = ParseConstraintReply(fmt::format(R"j({{"SymbolicConstraint": "{}"}})j", seventeen));
  ASSERT_FALSE(atoms);
  EXPECT_THAT(atoms.error().message, HasSubstr("65 atoms; at most 64"));
}

}  // namespace
}  // namespace ifl::constraints
