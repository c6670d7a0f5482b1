#include "constraints/parser.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "constraints/printer.h"
#include "core/rng.h"

namespace ifl::constraints {
namespace {

using ::testing::HasSubstr;

// Every constraint string of the paper's Table 8 (Appendix B.2.2), typed from the paper text,
// one cell per entry. The Packing (Blocks) cell "ProximitySafe(block, region_center) ∧" continues
// in the next cell, so the two are one constraint here.
const std::vector<std::string> kTable8 = {
    // Pyramid
    "StableOn(?block_top, ?block_bottom);",
    "ProximitySafe(?block_bottom);",
    "PathClear(?gripper, ?block);",
    "Before(place(block_top), place(?block_bottom));",
    "Distance(?block_bottom) ∈ [0, 0.04]",
    "Aligned(?block_bottom) ∧ On(block_top, ?block_bottom);",
    "Order(Place(block_bottom1), Place(block_bottom2), Place(block_top));",
    "Contact(block_top, ?block_bottom) ∧ CloseTogether(?block_bottom);",
    "CenterOfMass(block_top) ∈ SupportArea(?block_bottom)",
    // Line
    "StableOn(?block, ?table);",
    "Alignment(?block);",
    "Alignment_tolerance ∈ [-0.01, 0.01]",
    // Packing (Blocks)
    "ProximitySafe(?block, ?boundary);",
    "PlacementFeasible(?block, square_region);",
    "WithinBounds(?block, region_center, 2*block_size);",
    "ProximitySafe(block, region_center) ∧ WithinDistance(?block, region_center, ?max_distance)",
    // Unstack (Blocks)
    "StableOn(?block, ?bowl);",
    "ProximitySafe(?gripper, ?block);",
    "ClearOf(?gripper, ?obstacle);",
    "PlacementFeasible(green_block, green_bowl);",
    "Inside(green_block, green_bowl);",
    "Aligned(block_center, bowl_center);",
    "NotStacked(green_block, ?obstacle) ∧ offset_z > 0.03",
    // Packing (YCB)
    "ProximitySafe(?gripper, ?object);",
    "GraspFeasible(?grasp, ?object_pose);",
    "ProximitySafe(object, table_center);",
    "Distance(?object, table_center) < 0.06;",
    "PlacementFeasible(?object, center, threshold) ∧ threshold = 0.06;",
    "Graspable(?grasp, ?object);",
    "CollisionFree(?gripper, ?object)",
    // Stacking (YCB)
    "OnTop(object_a, object_b);",
    "ClearOf(object_a, surface);",
    "ClearSurface(object_b);",
    "PlacementFeasible(object_a, object_b);",
    "StableOn(object_a, object_b);",
    "AlignedForStacking(object_a, object_b);",
    "Graspable(?object, ?grasp) ∧ CollisionFree(?object)",
};

// The case studies (§4.4, B.2.3) and §3.3's examples.
const std::vector<std::string> kCaseStudies = {
    "ClearOf(gripper, object_5) ∧ ClearOf(gripper, object_6)",
    "Distance(?block_bottom) ∈ [0, 0.04]",
    "AlignedForStacking(object_a, object_b) ∧ PlacementFeasible(object_a, object_b)",
    "ProximitySafe(?object, ?neighbor) ∧ PathClear(?gripper, ?object)",
    "Dist(?pose, ?neighbor) ≥ δ_safe ∧ StableOn(?object, ?surface)",
    "ProximitySafe(gripper, object_5) ∧ offset_x ∈ [-0.02, 0.02]",
};

class Table8Test : public ::testing::TestWithParam<std::string> {};

TEST_P(Table8Test, ParsesAndRoundTrips) {
  auto parsed = ParseConstraint(GetParam());
  ASSERT_TRUE(parsed) << GetParam() << " -> " << parsed.error().ToString();
  ASSERT_FALSE(parsed->atoms.empty());
  const std::string printed = Print(*parsed);
  auto reparsed = ParseConstraint(printed);
  ASSERT_TRUE(reparsed) << printed << " -> " << reparsed.error().ToString();
  EXPECT_EQ(*reparsed, *parsed) << printed;
  EXPECT_EQ(Print(*reparsed), printed);
  // ASCII spelling parses to the same AST too.
  const std::string ascii = Print(*parsed, {.ascii = true});
  auto from_ascii = ParseConstraint(ascii);
  ASSERT_TRUE(from_ascii) << ascii << " -> " << from_ascii.error().ToString();
  EXPECT_EQ(*from_ascii, *parsed) << ascii;
}

INSTANTIATE_TEST_SUITE_P(PaperTable8, Table8Test, ::testing::ValuesIn(kTable8));
INSTANTIATE_TEST_SUITE_P(CaseStudies, Table8Test, ::testing::ValuesIn(kCaseStudies));

TEST(ParserTest, RelationalPredicateWithEntities) {
  auto c = ParseConstraint("ClearOf(gripper, object_5) ∧ ClearOf(gripper, object_6)");
  ASSERT_TRUE(c) << c.error().ToString();
  ASSERT_EQ(c->atoms.size(), 2u);
  EXPECT_TRUE(c->atoms[0].IsRelational());
  EXPECT_EQ(c->atoms[0].lhs,
            Term::Call("ClearOf", {Term::Symbol("gripper"), Term::Symbol("object_5")}));
  EXPECT_EQ(c->atoms[1].lhs.args[1], Term::Symbol("object_6"));
}

TEST(ParserTest, MembershipInInterval) {
  auto c = ParseConstraint("Distance(?block_bottom) ∈ [0, 0.04]");
  ASSERT_TRUE(c) << c.error().ToString();
  ASSERT_EQ(c->atoms.size(), 1u);
  const Atom& a = c->atoms[0];
  EXPECT_TRUE(a.has_comparison);
  EXPECT_EQ(a.op, CompareOp::kIn);
  EXPECT_EQ(a.lhs, Term::Call("Distance", {Term::Role("block_bottom")}));
  EXPECT_EQ(a.rhs, Term::Interval(Term::Number(0), Term::Number(0.04)));
  EXPECT_EQ(a.HeadName(), "Distance");
}

TEST(ParserTest, NegativeBoundsAndParameterNames) {
  auto c = ParseConstraint("Alignment_tolerance ∈ [-0.01, 0.01]");
  ASSERT_TRUE(c) << c.error().ToString();
  EXPECT_EQ(c->atoms[0].lhs, Term::Symbol("Alignment_tolerance"));
  EXPECT_EQ(c->atoms[0].rhs, Term::Interval(Term::Number(-0.01), Term::Number(0.01)));
}

TEST(ParserTest, NestedTermsInsideTemporalPredicates) {
  auto c = ParseConstraint("Before(place(block_top), place(?block_bottom))");
  ASSERT_TRUE(c) << c.error().ToString();
  EXPECT_EQ(c->atoms[0].lhs,
            Term::Call("Before", {Term::Call("place", {Term::Symbol("block_top")}),
                                  Term::Call("place", {Term::Role("block_bottom")})}));
}

TEST(ParserTest, ArithmeticArgumentsKeepPrecedence) {
  auto c = ParseConstraint("WithinBounds(?block, region_center, 2*block_size + 0.01)");
  ASSERT_TRUE(c) << c.error().ToString();
  const Term& size = c->atoms[0].lhs.args[2];
  EXPECT_EQ(size, Term::Arithmetic(
                      '+', Term::Arithmetic('*', Term::Number(2), Term::Symbol("block_size")),
                      Term::Number(0.01)));
  EXPECT_EQ(Print(*c), "WithinBounds(?block, region_center, 2 * block_size + 0.01)");
  auto grouped = ParseTerm("a - (b - c)");
  ASSERT_TRUE(grouped);
  EXPECT_EQ(Print(*grouped), "a - (b - c)");
  auto left = ParseTerm("(a - b) - c");
  ASSERT_TRUE(left);
  EXPECT_EQ(Print(*left), "a - b - c");
}

TEST(ParserTest, SetMembershipWithFunctionOnTheRight) {
  auto c = ParseConstraint("CenterOfMass(a) ∈ SupportArea(b)");
  ASSERT_TRUE(c) << c.error().ToString();
  EXPECT_EQ(c->atoms[0].rhs, Term::Call("SupportArea", {Term::Symbol("b")}));
}

TEST(ParserTest, AsciiSpellingsMatchUnicode) {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"Distance(?a) in [0, 0.04]", "Distance(?a) ∈ [0, 0.04]"},
      {"x <= 1 && y >= 2", "x ≤ 1 ∧ y ≥ 2"},
      {"x != 1 and On(a, b)", "x ≠ 1 ∧ On(a, b)"},
      {"x not in [0, 1]", "x ∉ [0, 1]"},
      {"not On(a, b)", "¬On(a, b)"},
      {"!On(a, b) & x == 2", "¬On(a, b) ∧ x = 2"},
      {"$x \\in [0, 1] \\wedge y \\leq 2$", "x ∈ [0, 1] ∧ y ≤ 2"},
      {"On(a, b) AND Inside(a, c)", "On(a, b) ∧ Inside(a, c)"},
  };
  for (const auto& [ascii, unicode] : pairs) {
    std::string text = ascii;
    if (text.front() == '$') text = text.substr(1, text.size() - 2);  // maths delimiters
    auto a = ParseConstraint(text);
    auto u = ParseConstraint(unicode);
    ASSERT_TRUE(a) << ascii << ": " << a.error().ToString();
    ASSERT_TRUE(u) << unicode << ": " << u.error().ToString();
    EXPECT_EQ(*a, *u) << ascii;
    EXPECT_EQ(Print(*a), unicode);
  }
}

TEST(ParserTest, CommaAndSemicolonSeparateConjunctsOnlyAtTopLevel) {
  auto c = ParseConstraint("On(a, b), Inside(b, c); x > 1;");
  ASSERT_TRUE(c) << c.error().ToString();
  ASSERT_EQ(c->atoms.size(), 3u);
  EXPECT_EQ(c->atoms[0].lhs.args.size(), 2u);
  EXPECT_EQ(Print(*c), "On(a, b) ∧ Inside(b, c) ∧ x > 1");
}

TEST(ParserTest, LispStyleApplicationsReadAsCalls) {
  auto c = ParseConstraint("(clear_path object_1) ∧ (before (place a) (place ?b))");
  ASSERT_TRUE(c) << c.error().ToString();
  EXPECT_EQ(Print(*c), "clear_path(object_1) ∧ before(place(a), place(?b))");
  // grouping and calls inside parentheses are not lists
  auto grouped = ParseConstraint("(x) > 1 ∧ (On(a, b))");
  ASSERT_TRUE(grouped) << grouped.error().ToString();
  EXPECT_EQ(Print(*grouped), "x > 1 ∧ On(a, b)");
  auto open = ParseConstraint("(clear_path object_1");
  ASSERT_FALSE(open);
  EXPECT_EQ(open.error().where, "constraint:1:21");
}

TEST(ParserTest, UnknownPredicatesAreKept) {
  auto c = ParseConstraint("FrobnicateSafely(?widget, table)");
  ASSERT_TRUE(c) << c.error().ToString();
  EXPECT_EQ(c->atoms[0].lhs.name, "FrobnicateSafely");
}

TEST(ParserTest, OpenIntervalsAndGroupingRoundTrip) {
  for (const std::string text : {"x ∈ (0, 0.04]", "x ∈ [0, 0.04)", "x ∈ (0, 1)", "y ≥ (a + b) * 2",
                                 "z = -(0.5)", "z = -x", "w < 1e-05"}) {
    auto c = ParseConstraint(text);
    ASSERT_TRUE(c) << text << ": " << c.error().ToString();
    EXPECT_EQ(Print(*c), text);
  }
}

TEST(ParserTest, RolesAndSymbolsAreCollected) {
  auto c = ParseConstraint("PlacementFeasible(?object, center, threshold) ∧ threshold = 0.06");
  ASSERT_TRUE(c);
  EXPECT_EQ(Roles(*c), std::vector<std::string>{"object"});
  EXPECT_EQ(Symbols(*c), (std::vector<std::string>{"center", "threshold"}));
}

struct Malformed {
  std::string text;
  std::string where;     // expected "constraint:<line>:<column>"
  std::string expected;  // a fragment of the message
};

void PrintTo(const Malformed& m, std::ostream* os) { *os << m.text; }

class MalformedTest : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedTest, ReportsPositionAndExpectation) {
  const Malformed& m = GetParam();
  auto c = ParseConstraint(m.text);
  ASSERT_FALSE(c) << m.text << " parsed as " << Print(*c);
  EXPECT_EQ(c.error().code, ErrorCode::kParse);
  EXPECT_EQ(c.error().where, m.where) << c.error().ToString();
  EXPECT_THAT(c.error().message, HasSubstr(m.expected)) << c.error().ToString();
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedTest,
    ::testing::Values(
        Malformed{"", "constraint:1:1", "constraint is empty"},
        Malformed{"ClearOf(gripper object_5)", "constraint:1:17", "expected ',' or ')'"},
        Malformed{"ClearOf(gripper, object_5", "constraint:1:26", "found end of input"},
        Malformed{"ProximitySafe(block, region_center) ∧", "constraint:1:38", "after '∧'"},
        Malformed{"Distance(?a) ∈ [0, 0.04", "constraint:1:24", "close the interval"},
        Malformed{"Distance(?a) ∈ [0 0.04]", "constraint:1:19", "expected ','"},
        Malformed{"On(a, b) ∨ On(a, c)", "constraint:1:10", "disjunction"},
        Malformed{"On(a, b) On(a, c)", "constraint:1:10", "expected '∧'"},
        Malformed{"0.04 ∧ On(a, b)", "constraint:1:6", "expected a comparison operator"},
        Malformed{"x > [0, 1]", "constraint:1:1", "interval can only follow"},
        Malformed{"On(a, #b)", "constraint:1:7", "unexpected character '#'"},
        Malformed{"On(?, b)", "constraint:1:4", "role name"},
        Malformed{"x ∈ [0, 1] < 2", "constraint:1:12", "second comparison"},
        Malformed{"On(a, b) ∧\n  Inside(a, ]", "constraint:2:13", "expected a name"},
        Malformed{"x > 1e999", "constraint:1:5", "out of range"}));

// Random and mutated byte strings must never crash the parser; whatever parses must print to
// text that parses back to the same AST.
TEST(ParserRobustnessTest, RandomInputsNeverCrashAndParsedOnesRoundTrip) {
  Rng rng(20261213);
  const std::vector<std::string> alphabet = {
      "(", ")",  "[",   "]",  ",",   ";", "?",    "-",   "+",    "*",        "/",   "∧", "∈",
      "≤", "¬",  "and", "in", "not", " ", "0.04", "1e3", "a",    "On",       "x_1", "δ", "\\in",
      "{", "_{", "}",   ".",  "<",   "=", "!",    "\n",  "\xff", "\xe2\x88", "\""};
  int parsed_count = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string text;
    const int n = static_cast<int>(rng.UniformInt(25));
    for (int k = 0; k < n; ++k) {
      if (rng.Uniform() < 0.1) {
        text += static_cast<char>(rng.UniformInt(256));
      } else {
        text += alphabet[rng.UniformInt(alphabet.size())];
      }
    }
    auto c = ParseConstraint(text);
    if (!c) {
      EXPECT_FALSE(c.error().where.empty()) << text;
      continue;
    }
    ++parsed_count;
    const std::string printed = Print(*c);
    auto again = ParseConstraint(printed);
    ASSERT_TRUE(again) << "input: " << text << "\nprinted: " << printed << "\n"
                       << again.error().ToString();
    EXPECT_EQ(*again, *c) << printed;
  }
  EXPECT_GT(parsed_count, 100);  // the generator does reach valid constraints
  // deep nesting is an error, not a stack overflow
  EXPECT_FALSE(ParseConstraint(std::string(100000, '(') + "x"));
  EXPECT_FALSE(ParseConstraint(std::string(100000, '-') + "x > 1"));
}

}  // namespace
}  // namespace ifl::constraints
