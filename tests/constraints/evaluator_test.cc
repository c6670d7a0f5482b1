// The evaluator of the constraint notation on hand-built world states: every predicate true,
// false and at its boundary; quantifiers, counts; unknown predicates and unbound roles are
// "not checkable" with their location.
#include "constraints/evaluator.h"

#include <gtest/gtest.h>

namespace ifl::constraints {
namespace {

ObjectView Block(std::string name, std::string color, double x, double y, double z) {
  return {std::move(name), "block", std::move(color), Vec3(x, y, z), Vec3::Constant(0.02),
          std::nullopt};
}

ObjectView Bowl(std::string name, std::string color, double x, double y) {
  // The twin's bowl at reported z = 0.03: floor at 0.01, rim at 0.045, inner radius 0.055.
  return {std::move(name), "bowl", std::move(color), Vec3(x, y, 0.0275), Vec3(0.055, 0.055, 0.0175),
          std::nullopt};
}

WorldView Scene() {
  WorldView w;
  w.points["table_center"] = Vec3(0, -0.5, 0);
  w.objects = {Bowl("object_0", "red", 0.1, -0.5),            // red bowl
               Block("object_1", "red", 0.1, -0.5, 0.032),    // in the red bowl
               Block("object_2", "blue", -0.1, -0.4, 0.02),   // on the table
               Block("object_3", "green", -0.1, -0.4, 0.06),  // on object_2
               Block("object_4", "red", 0.0, -0.6, 0.02)};    // on the table
  return w;
}

Truth Eval(std::string_view text, const WorldView& w, const WorldView* initial = nullptr,
           std::string* reason = nullptr) {
  auto f = ParseFormula(text, "goal");
  EXPECT_TRUE(f.has_value()) << (f ? "" : f.error().ToString());
  if (!f) return Truth::kNotCheckable;
  EvaluationContext c;
  c.state = &w;
  c.initial = initial;
  Verdict v = Evaluate(*f, c);
  if (reason != nullptr) *reason = v.reason;
  return v.truth;
}

TEST(Evaluator, OnTrueFalseAndBoundary) {
  WorldView w = Scene();
  EXPECT_EQ(Eval("On(object_3, object_2)", w), Truth::kTrue);
  EXPECT_EQ(Eval("On(object_2, object_3)", w), Truth::kFalse);
  EXPECT_EQ(Eval("On(object_2, table)", w), Truth::kTrue);
  EXPECT_EQ(Eval("On(object_3, table)", w), Truth::kFalse);
  // Boundary: 6 mm gap holds, 7 mm does not; the centre may sit at the footprint's edge.
  w.objects[3].center.z() = 0.06 + 0.006 - 1e-9;
  EXPECT_EQ(Eval("On(object_3, object_2)", w), Truth::kTrue);
  w.objects[3].center.z() = 0.067;
  EXPECT_EQ(Eval("On(object_3, object_2)", w), Truth::kFalse);
  w = Scene();
  w.objects[3].center.x() = -0.1 + 0.0199;
  EXPECT_EQ(Eval("On(object_3, object_2)", w), Truth::kTrue);
  w.objects[3].center.x() = -0.1 + 0.0201;
  std::string reason;
  EXPECT_EQ(Eval("On(object_3, object_2)", w, nullptr, &reason), Truth::kFalse);
  EXPECT_NE(reason.find("object_3"), std::string::npos) << reason;
  EXPECT_NE(reason.find("outside"), std::string::npos) << reason;
  EXPECT_EQ(Eval("¬On(object_3, object_2)", w), Truth::kTrue);
}

TEST(Evaluator, InsideAboveStableOn) {
  WorldView w = Scene();
  EXPECT_EQ(Eval("Inside(object_1, object_0)", w), Truth::kTrue);
  EXPECT_EQ(Eval("Inside(object_4, object_0)", w), Truth::kFalse);
  w.objects[1].center.x() = 0.1 + 0.0549;  // just inside the rim radius
  EXPECT_EQ(Eval("Inside(object_1, object_0)", w), Truth::kTrue);
  w.objects[1].center.x() = 0.1 + 0.0551;
  EXPECT_EQ(Eval("Inside(object_1, object_0)", w), Truth::kFalse);
  w = Scene();
  EXPECT_EQ(Eval("Above(object_3, object_2)", w), Truth::kTrue);
  EXPECT_EQ(Eval("Below(object_2, object_3)", w), Truth::kTrue);
  EXPECT_EQ(Eval("Above(object_2, object_3)", w), Truth::kFalse);
  // StableOn needs velocities: without them it is not checkable, with them it is decided.
  EXPECT_EQ(Eval("StableOn(object_3, object_2)", w), Truth::kNotCheckable);
  w.objects[3].speed = 0.01;
  EXPECT_EQ(Eval("StableOn(object_3, object_2)", w), Truth::kTrue);
  w.objects[3].speed = 0.2;
  EXPECT_EQ(Eval("StableOn(object_3, object_2)", w), Truth::kFalse);
}

TEST(Evaluator, MeasuredFunctions) {
  WorldView w = Scene();
  EXPECT_EQ(Eval("Height(object_3) ∈ [0.079, 0.081]", w), Truth::kTrue);
  EXPECT_EQ(Eval("Height(object_2) > 0.05", w), Truth::kFalse);
  EXPECT_EQ(Eval("Distance(object_4, table_center) ≤ 0.1", w), Truth::kTrue);
  EXPECT_EQ(Eval("Distance(object_4, table_center) < 0.0999", w), Truth::kFalse);  // 0.1 (xy)
  EXPECT_EQ(Eval("Distance(object_4, table_center) ≤ 0.1 - 0.0201", w), Truth::kFalse);
  EXPECT_EQ(Eval("Offset_x(object_3, object_2) = 0", w), Truth::kTrue);
  EXPECT_EQ(Eval("Offset_y(object_2, object_4) ∈ [0.199, 0.201]", w), Truth::kTrue);
  EXPECT_EQ(Eval("Offset_y(object_2, object_4) ∈ (0.201, 0.3]", w), Truth::kFalse);
  // Clearance: box gaps 0.06 m in x and 0.16 m in y, so |(0.06, 0.16)| = 0.171 m.
  EXPECT_EQ(Eval("Clearance(object_4, object_2) ≥ 0.1", w), Truth::kTrue);
  EXPECT_EQ(Eval("ClearOf(object_4, object_2, 0.2)", w), Truth::kFalse);
  // Touching stacked blocks: clearance 0, not clear of each other.
  EXPECT_EQ(Eval("ClearOf(object_3, object_2)", w), Truth::kFalse);
  EXPECT_EQ(Eval("Clearance(object_3, object_2) = 0", w), Truth::kTrue);
}

// CollisionFree on the state's boxes: interpenetration beyond the contact tolerance collides;
// resting on a block (touching) and lying inside a bowl do not.
TEST(Evaluator, CollisionFreeOnTheBoxes) {
  WorldView w = Scene();
  EXPECT_EQ(Eval("CollisionFree(object_3)", w), Truth::kTrue);  // rests on object_2
  EXPECT_EQ(Eval("CollisionFree(object_1)", w), Truth::kTrue);  // inside the red bowl
  EXPECT_EQ(Eval("CollisionFree(object_0, object_1)", w), Truth::kTrue);
  w.objects[4].center = Vec3(-0.1 + 0.033, -0.4, 0.02);  // 7 mm into object_2
  std::string reason;
  EXPECT_EQ(Eval("CollisionFree(object_4)", w, nullptr, &reason), Truth::kFalse);
  EXPECT_NE(reason.find("object_2 (0.0070 m deep)"), std::string::npos) << reason;
  EXPECT_EQ(Eval("CollisionFree(object_4, object_3)", w), Truth::kTrue);  // not that one
  w.objects[4].center.x() = -0.1 + 0.035;  // 5 mm: within the 6 mm contact tolerance
  EXPECT_EQ(Eval("CollisionFree(object_4, object_2)", w), Truth::kTrue);
  EXPECT_EQ(Eval("CollisionFree(object_4, object_4)", w), Truth::kNotCheckable);
  EXPECT_EQ(Eval("CollisionFree(object_9)", w), Truth::kNotCheckable);
}

// Reachable asks the robot (EvaluationContext::robot); without one it is not checkable, never
// guessed.
class FarIsUnreachable final : public RobotQueries {
 public:
  bool Reachable(const Vec3& point, std::string& detail) const override {
    ++queries;
    detail = "fake reach: |xy| < 0.55";
    return point.head<2>().norm() < 0.55;
  }
  mutable int queries = 0;
};

TEST(Evaluator, ReachableAsksTheRobot) {
  WorldView w = Scene();
  w.objects[4].center = Vec3(0.0, -0.6, 0.02);  // 0.6 m from the base
  auto f = ParseFormula("Reachable(object_2) ∧ Reachable(object_4, gripper)", "constraint");
  ASSERT_TRUE(f) << f.error().ToString();
  EvaluationContext c;
  c.state = &w;
  Verdict none = Evaluate(*f, c);
  EXPECT_EQ(none.truth, Truth::kNotCheckable);
  EXPECT_NE(none.reason.find("robot's kinematics"), std::string::npos) << none.reason;
  FarIsUnreachable robot;
  c.robot = &robot;
  Verdict v = Evaluate(*f, c);
  EXPECT_EQ(v.truth, Truth::kFalse);
  EXPECT_NE(v.reason.find("object_4"), std::string::npos) << v.reason;
  EXPECT_EQ(robot.queries, 2);
  auto g = ParseFormula("Reachable(object_2, object_3)", "constraint");
  ASSERT_TRUE(g);
  EXPECT_EQ(Evaluate(*g, c).truth, Truth::kNotCheckable);  // the second argument is the gripper
  auto all = ParseFormula("∀ b ∈ blocks(): Reachable(b)", "goal");
  ASSERT_TRUE(all);
  EXPECT_EQ(Evaluate(*all, c).truth, Truth::kFalse);
  w.objects[4].center.y() = -0.45;
  EXPECT_EQ(Evaluate(*all, c).truth, Truth::kTrue);
}

TEST(Evaluator, QuantifiersAndCounts) {
  WorldView w = Scene();
  EXPECT_EQ(Eval("∀ b ∈ blocks(red): Distance(b, table_center) ≤ 0.2", w), Truth::kTrue);
  std::string reason;
  EXPECT_EQ(Eval("forall b in blocks(red): Inside(b, object_0)", w, nullptr, &reason),
            Truth::kFalse);
  EXPECT_NE(reason.find("object_4"), std::string::npos) << reason;  // names the failing block
  EXPECT_EQ(Eval("exists b in blocks(red): Inside(b, object_0)", w), Truth::kTrue);
  EXPECT_EQ(Eval("∀ b ∈ blocks(purple): On(b, table)", w), Truth::kTrue);  // vacuous
  EXPECT_EQ(Eval("Count(blocks(red)) = 2", w), Truth::kTrue);
  EXPECT_EQ(Eval("Count(blocks()) = 4 ∧ Count(bowls()) = 1", w), Truth::kTrue);
  EXPECT_EQ(Eval("CountInside(blocks(red), object_0) ≥ 2", w), Truth::kFalse);
  EXPECT_EQ(Eval("CountOn(blocks(), table) = 2", w), Truth::kTrue);
}

TEST(Evaluator, UnmovedNeedsTheInitialState) {
  WorldView initial = Scene();
  WorldView w = Scene();
  w.objects[4].center.x() += 0.05;
  EXPECT_EQ(Eval("Unmoved(object_2)", w), Truth::kNotCheckable);
  EXPECT_EQ(Eval("Unmoved(object_2)", w, &initial), Truth::kTrue);
  EXPECT_EQ(Eval("Unmoved(object_4)", w, &initial), Truth::kFalse);
  EXPECT_EQ(Eval("Moved(object_4)", w, &initial), Truth::kTrue);
  EXPECT_EQ(Eval("∀ b ∈ blocks(blue): Unmoved(b)", w, &initial), Truth::kTrue);
  EXPECT_EQ(Eval("Displacement(object_4) ∈ [0.049, 0.051]", w, &initial), Truth::kTrue);
}

TEST(Evaluator, NotCheckableIsLocatedNeverGuessed) {
  WorldView w = Scene();
  auto f = ParseFormula("On(object_3, object_2) ∧ Levitates(object_1)", "goal.toml:7");
  ASSERT_TRUE(f.has_value());
  EvaluationContext c;
  c.state = &w;
  Verdict v = Evaluate(*f, c);
  EXPECT_EQ(v.truth, Truth::kNotCheckable);
  EXPECT_NE(v.reason.find("goal.toml:7:1:26"), std::string::npos) << v.reason;
  EXPECT_NE(v.reason.find("unknown predicate 'Levitates'"), std::string::npos) << v.reason;
  // A false atom decides the conjunction even beside a not-checkable one.
  f = ParseFormula("On(object_2, object_3) ∧ Levitates(object_1)");
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(Evaluate(*f, c).truth, Truth::kFalse);
  // An unbound role, an unknown object, a wrong arity, a parameter symbol.
  EXPECT_EQ(Eval("On(?top, object_2)", w), Truth::kNotCheckable);
  EXPECT_EQ(Eval("On(object_9, object_2)", w), Truth::kNotCheckable);
  EXPECT_EQ(Eval("On(object_3)", w), Truth::kNotCheckable);
  EXPECT_EQ(Eval("offset_z > 0.03", w), Truth::kNotCheckable);
  // A bound role evaluates.
  f = ParseFormula("On(?top, ?bottom)");
  ASSERT_TRUE(f.has_value());
  c.roles = {{"top", "object_3"}, {"bottom", "object_2"}};
  EXPECT_EQ(Evaluate(*f, c).truth, Truth::kTrue);
}

TEST(Evaluator, FormulaSyntaxErrorsAreLocated) {
  auto f = ParseFormula("forall b blocks(red): On(b, table)", "t.toml:3");
  ASSERT_FALSE(f.has_value());
  EXPECT_EQ(f.error().where, "t.toml:3:1:10");
  f = ParseFormula("∀ b ∈ blocks(red) On(b, table)", "t.toml:3");
  ASSERT_FALSE(f.has_value());
  EXPECT_NE(f.error().message.find("':'"), std::string::npos);
  f = ParseFormula("∀ b ∈ blocks(red): On(b, table", "t.toml:3");
  ASSERT_FALSE(f.has_value());
  EXPECT_NE(f.error().where.find("t.toml:3:1:"), std::string::npos) << f.error().where;
  // An unknown set is a not-checkable verdict, not a parse error.
  WorldView w = Scene();
  EXPECT_EQ(Eval("∀ b ∈ cups(red): On(b, table)", w), Truth::kNotCheckable);
}

TEST(Evaluator, EvaluateAllCombines) {
  WorldView w = Scene();
  std::vector<Formula> fs;
  for (const char* t : {"On(object_3, object_2)", "Inside(object_1, object_0)"}) {
    fs.push_back(*ParseFormula(t));
  }
  EvaluationContext c;
  c.state = &w;
  EXPECT_EQ(EvaluateAll(fs, c).truth, Truth::kTrue);
  fs.push_back(*ParseFormula("Inside(object_4, object_0)"));
  const Verdict v = EvaluateAll(fs, c);
  EXPECT_EQ(v.truth, Truth::kFalse);
  EXPECT_NE(v.reason.find("object_4"), std::string::npos);
  EXPECT_EQ(v.objects,
            (std::vector<std::string>{"object_0", "object_1", "object_2", "object_3", "object_4"}));
}

}  // namespace
}  // namespace ifl::constraints
