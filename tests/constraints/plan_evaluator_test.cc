// The evaluator's plan and parameter semantics (docs/constraints.md, "Plans" and "Parameters"):
// Before/After/Order, ActionCount, Moves, MovedCount on plans read by ReadPlan; gen_domain
// parameters as values; the intervals ParameterBounds reads; unbound roles, not checkable or
// quantified.
#include <gtest/gtest.h>

#include "constraints/evaluator.h"
#include "constraints/parameter_bounds.h"
#include "constraints/plan_view.h"

namespace ifl::constraints {
namespace {

ObjectView Cube(std::string name, double x, double y, double z) {
  return {std::move(name), "block", "red", Vec3(x, y, z), Vec3::Constant(0.02), std::nullopt};
}

WorldView Table() {
  WorldView w;
  w.objects = {Cube("object_1", 0.0, -0.5, 0.02), Cube("object_2", 0.1, -0.5, 0.02),
               Cube("object_3", -0.1, -0.4, 0.02)};
  return w;
}

// Stack object_1 on object_2, then object_3 on object_1.
Plan Stack() {
  return {Action{"pick", {0.0, -0.5, 0.02}}, Action{"place", {0.1, -0.5, 0.06}},
          Action{"pick", {-0.1, -0.4, 0.02}}, Action{"place", {0.1, -0.5, 0.10}}};
}

struct Evaluated {
  Truth truth;
  std::string reason;
};

Evaluated PlanEvaluatorEval(std::string_view text, const EvaluationContext& c) {
  auto f = ParseFormula(text, "c");
  EXPECT_TRUE(f.has_value()) << (f ? "" : f.error().ToString());
  if (!f) return {Truth::kNotCheckable, ""};
  Verdict v = Evaluate(*f, c);
  return {v.truth, v.reason};
}

TEST(PlanView, ReadsPicksPlacesAndPredictsTheStack) {
  const WorldView w = Table();
  const PlanReading r = ReadPlan(Stack(), w);
  ASSERT_EQ(r.plan.steps.size(), 4u);
  EXPECT_EQ(r.plan.steps[0].objects, std::vector<std::string>{"object_1"});
  EXPECT_EQ(r.plan.steps[3].objects, std::vector<std::string>{"object_3"});
  const ObjectView* o1 = r.predicted.Find("object_1");
  const ObjectView* o3 = r.predicted.Find("object_3");
  EXPECT_NEAR(o1->center.x(), 0.1, 1e-12);
  EXPECT_NEAR(o1->Bottom(), 0.04, 1e-12);  // dropped onto object_2's top
  EXPECT_NEAR(o3->Bottom(), 0.08, 1e-12);
  EvaluationContext c;
  c.state = &r.predicted;
  EXPECT_EQ(PlanEvaluatorEval("On(object_1, object_2) ∧ On(object_3, object_1)", c).truth,
            Truth::kTrue);
  // A pick that misses every object acts on nothing, and the place then moves nothing.
  const PlanReading miss =
      ReadPlan({Action{"pick", {0.3, -0.3, 0.02}}, Action{"place", {0.0, 0.0, 0.0}}}, w);
  EXPECT_TRUE(miss.plan.steps[0].objects.empty());
  EXPECT_TRUE(miss.plan.steps[1].objects.empty());
  // Just inside and just outside the attach radius (0.025 m from the tip at z - 0.005).
  EXPECT_EQ(ReadPlan({Action{"pick", {0.0 + 0.0249, -0.5, 0.025}}}, w).plan.steps[0].objects.size(),
            1u);
  EXPECT_TRUE(
      ReadPlan({Action{"pick", {0.0 + 0.0251, -0.5, 0.025}}}, w).plan.steps[0].objects.empty());
}

TEST(PlanPredicates, BeforeAfterOrderTrueFalseAndNever) {
  const WorldView w = Table();
  const PlanReading r = ReadPlan(Stack(), w);
  EvaluationContext c;
  c.state = &r.predicted;
  c.plan = &r.plan;
  EXPECT_EQ(PlanEvaluatorEval("Before(object_1, object_3)", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("Before(object_3, object_1)", c).truth, Truth::kFalse);
  EXPECT_EQ(PlanEvaluatorEval("After(object_3, object_1)", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("Before(pick(object_3), place(object_1))", c).truth, Truth::kFalse);
  EXPECT_EQ(PlanEvaluatorEval("Before(place(object_1), pick(object_3))", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("Order(pick(object_1), place(object_1), pick(object_3))", c).truth,
            Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("Order(pick(object_1), pick(object_3), place(object_1))", c).truth,
            Truth::kFalse);
  // Boundary: the same step is not before itself; an object the plan never touches is never.
  EXPECT_EQ(PlanEvaluatorEval("Before(object_1, pick(object_1))", c).truth, Truth::kFalse);
  const Evaluated never = PlanEvaluatorEval("Before(object_2, object_1)", c);
  EXPECT_EQ(never.truth, Truth::kFalse);
  EXPECT_NE(never.reason.find("never"), std::string::npos) << never.reason;
  EXPECT_EQ(PlanEvaluatorEval("Before(0, 3)", c).truth, Truth::kTrue);
  // Without a plan, plan predicates are not checkable.
  EvaluationContext no_plan;
  no_plan.state = &w;
  const Evaluated e = PlanEvaluatorEval("Before(object_1, object_3)", no_plan);
  EXPECT_EQ(e.truth, Truth::kNotCheckable);
  EXPECT_NE(e.reason.find("c:1:1"), std::string::npos) << e.reason;
}

TEST(PlanPredicates, ActionCountMovesAndMovedCount) {
  const WorldView w = Table();
  const PlanReading r = ReadPlan(Stack(), w);
  EvaluationContext c;
  c.state = &r.predicted;
  c.plan = &r.plan;
  EXPECT_EQ(PlanEvaluatorEval("ActionCount() = 4", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("ActionCount() ≤ 3", c).truth, Truth::kFalse);
  EXPECT_EQ(PlanEvaluatorEval("ActionCount(pick) = 2", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("MovedCount() = 2", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("Moves(object_3)", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("Moves(object_2)", c).truth, Truth::kFalse);
  // Unmoved/Moved without an initial state fall back to the plan.
  EXPECT_EQ(PlanEvaluatorEval("Unmoved(object_2) ∧ Moved(object_1)", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("Unmoved(object_1)", c).truth, Truth::kFalse);
}

TEST(ParameterSemantics, ParametersAreValuesAtTheirBounds) {
  const WorldView w = Table();
  EvaluationContext c;
  c.state = &w;
  c.parameters = {{"offset_z", 0.05}, {"place_z", 0.048}};
  EXPECT_EQ(PlanEvaluatorEval("offset_z > 0.03", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("offset_z < 0.03", c).truth, Truth::kFalse);
  EXPECT_EQ(PlanEvaluatorEval("offset_z ≤ 0.05", c).truth, Truth::kTrue);   // boundary, closed
  EXPECT_EQ(PlanEvaluatorEval("offset_z < 0.05", c).truth, Truth::kFalse);  // boundary, open
  EXPECT_EQ(PlanEvaluatorEval("place_z(?middle) ∈ [0.048, 0.056]", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("place_z(?middle) ∈ (0.048, 0.056]", c).truth, Truth::kFalse);
  const Evaluated unknown = PlanEvaluatorEval("offset_q > 0", c);
  EXPECT_EQ(unknown.truth, Truth::kNotCheckable);
  EXPECT_NE(unknown.reason.find("neither a gen_domain parameter"), std::string::npos)
      << unknown.reason;
}

TEST(ParameterSemantics, BoundsReadFromIntervalsAndComparisons) {
  auto f = ParseFormula(
      "place_z(?m) ∈ [0.048, 0.056] ∧ 0.01 < offset_x ∧ offset_y ≤ -0.02 ∧ "
      "Clearance(?a, ?b) > 0.004",
      "c");
  ASSERT_TRUE(f.has_value()) << f.error().ToString();
  const auto b = ParameterBounds(*f, {"place_z", "offset_x", "offset_y"});
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].parameter, "place_z");
  EXPECT_DOUBLE_EQ(b[0].lo, 0.048);
  EXPECT_DOUBLE_EQ(b[0].hi, 0.056);
  EXPECT_EQ(b[1].parameter, "offset_x");
  EXPECT_DOUBLE_EQ(b[1].lo, 0.01);
  EXPECT_TRUE(b[1].lower_open);
  EXPECT_EQ(b[2].parameter, "offset_y");
  EXPECT_DOUBLE_EQ(b[2].hi, -0.02);
  EXPECT_FALSE(b[2].upper_open);
  EXPECT_EQ(b[0].where, "c:1:1");
}

TEST(Roles, UnboundRolesNotCheckableOrQuantified) {
  WorldView w = Table();
  w.objects[2].center = Vec3(0.145, -0.5, 0.02);  // 5 mm from object_2
  EvaluationContext c;
  c.state = &w;
  const Evaluated unbound = PlanEvaluatorEval("Clearance(?a, ?b) > 0.004", c);
  EXPECT_EQ(unbound.truth, Truth::kNotCheckable);
  EXPECT_NE(unbound.reason.find("?a"), std::string::npos) << unbound.reason;
  EXPECT_NE(unbound.reason.find("c:1:1"), std::string::npos) << unbound.reason;
  c.roles = {{"a", "object_2"}, {"b", "object_3"}};
  EXPECT_EQ(PlanEvaluatorEval("Clearance(?a, ?b) > 0.004", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("Clearance(?a, ?b) > 0.006", c).truth, Truth::kFalse);
  // Quantified: every pair of distinct objects (object_2 and object_3 are 5 mm apart).
  c.roles.clear();
  c.quantify_unbound_roles = true;
  EXPECT_EQ(PlanEvaluatorEval("Clearance(?a, ?b) > 0.004", c).truth, Truth::kTrue);
  EXPECT_EQ(PlanEvaluatorEval("Clearance(?a, ?b) > 0.006", c).truth, Truth::kFalse);
  // A bound role and a quantified one: ?b ranges over the objects other than ?a's.
  c.roles = {{"a", "object_1"}};
  EXPECT_EQ(PlanEvaluatorEval("Clearance(?a, ?b) > 0.006", c).truth, Truth::kTrue);
}

}  // namespace
}  // namespace ifl::constraints
