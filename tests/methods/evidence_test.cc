// The evidence check of induced constraints (methods/constraint_evidence.h) on synthetic sample
// sets: the separation per atom, contradicted constraints, not-checkable atoms with their
// location, plan atoms on the samples' grounded plans, roles the diagnosis names.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "domains/blocks/blocks_instance.h"
#include "domains/task_registry.h"
#include "methods/constraint_evidence.h"

namespace ifl::methods {
namespace {

using ::testing::HasSubstr;

std::unique_ptr<domains::TaskInstance> Instance() {
  sim::Scene scene;
  scene.objects.push_back({"object_1",
                           sim::ObjectKind::kBlock,
                           "red",
                           {1, 0, 0, 1},
                           Pose::FromXyzRpy(0.0, -0.5, 0.02, 0, 0, 0)});
  scene.objects.push_back({"object_2",
                           sim::ObjectKind::kBlock,
                           "blue",
                           {0, 0, 1, 1},
                           Pose::FromXyzRpy(0.1, -0.5, 0.02, 0, 0, 0)});
  auto instance = blocks::MakeTabletopInstance(*domains::FindTask("unstack"), scene, 1);
  EXPECT_TRUE(instance) << instance.error().ToString();
  return std::move(*instance);
}

// 37 failing samples with x = 0.004 i < 0.2 and 12 passing ones with x >= 0.2; each plan picks
// object_1 and places it at (x, -0.5).
PlanCheck Samples() {
  PlanCheck check;
  check.outcome = CheckOutcome::kInfeasible;
  ccsp::CcspResult r;
  r.parameters = {{"x", ccsp::ValueShape::kNumber}};
  for (int i = 0; i < 49; ++i) {
    ccsp::SampleOutcome s;
    const bool pass = i >= 37;
    const double x = pass ? 0.2 + 0.001 * i : 0.004 * i;
    s.status = pass ? ccsp::SampleStatus::kFeasible : ccsp::SampleStatus::kViolation;
    s.values = {x};
    s.plan = {Action{"pick", {0.0, -0.5, 0.02}}, Action{"place", {x, -0.5, 0.02}}};
    r.samples.push_back(std::move(s));
  }
  check.ccsp = std::move(r);
  return check;
}

std::vector<ConstraintEvidence> Check(std::string_view text, const PlanCheck& check,
                                      std::map<std::string, std::string> roles = {}) {
  auto f = constraints::ParseFormula(text, "constraint");
  EXPECT_TRUE(f.has_value()) << (f ? "" : f.error().ToString());
  const auto instance = Instance();
  return CheckEvidence(f->body, text, check, *instance, roles);
}

TEST(Evidence, SeparationOnFailingAndPassingSamples) {
  const auto e = Check("x ≥ 0.2", Samples());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].Summary(), "holds on 0/37 failing and 12/12 passing samples");
  EXPECT_FALSE(e[0].contradicted);
  // Boundary: the first passing sample is at exactly x = 0.2 + 0.001 * 37.
  EXPECT_EQ(Check("x > 0.2 + 0.001 * 37", Samples())[0].passing_holds, 11);
  EXPECT_EQ(Check("x ≥ 0.2 + 0.001 * 37", Samples())[0].passing_holds, 12);
}

TEST(Evidence, ContradictedConstraintsAreFlagged) {
  const auto all = Check("x ≥ 0", Samples());
  EXPECT_TRUE(all[0].contradicted);
  EXPECT_THAT(all[0].Summary(), HasSubstr("holds on 37/37 failing"));
  EXPECT_THAT(all[0].Summary(), HasSubstr("CONTRADICTED"));
  const auto reversed = Check("x < 0.1", Samples());  // favours the failing samples
  EXPECT_TRUE(reversed[0].contradicted);
  EXPECT_THAT(reversed[0].contradiction, HasSubstr("more often on failing"));
  PlanCheck none = Samples();
  for (auto& s : none.ccsp->samples) s.status = ccsp::SampleStatus::kViolation;
  EXPECT_FALSE(Check("x < 0.1", none)[0].contradicted);  // no passing samples to compare with
}

TEST(Evidence, PerAtomWithStatePlanAndNotCheckableAtoms) {
  const auto e = Check(
      "x ≥ 0.2 ∧ ActionCount() = 2 ∧ Distance(object_1, object_2) > 0.05 ∧ Levitates(object_1)",
      Samples());
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[1].Summary().substr(0, 42), "holds on 37/37 failing and 12/12 passing s");
  // The predicted state: object_1 placed at x is more than 5 cm from object_2 (x = 0.1) for
  // the failing x = 0.004 i with i < 13 and for every passing x.
  EXPECT_EQ(e[2].failing_checked, 37);
  EXPECT_EQ(e[2].failing_holds, 13);
  EXPECT_EQ(e[2].passing_holds, 12);
  EXPECT_FALSE(e[3].checkable);
  EXPECT_THAT(e[3].Summary(), HasSubstr("unknown predicate 'Levitates'"));
  EXPECT_THAT(e[3].Summary(), HasSubstr("constraint:1:"));
}

TEST(Evidence, RolesFromTheDiagnosisOrQuantified) {
  const std::vector<std::string> objects{"object_1", "object_2"};
  const auto roles =
      RolesFromDiagnosis("the mover ?moved = object_1, ?other: object_2, ?x = ghost", objects);
  EXPECT_EQ(roles,
            (std::map<std::string, std::string>{{"moved", "object_1"}, {"other", "object_2"}}));
  const auto bound = Check("Moves(?moved)", Samples(), roles);
  EXPECT_EQ(bound[0].failing_holds, 37);
  const auto quantified = Check("Moves(?any)", Samples());  // every object: object_2 never moves
  EXPECT_EQ(quantified[0].failing_holds, 0);
  EXPECT_EQ(quantified[0].failing_checked, 37);
}

}  // namespace
}  // namespace ifl::methods
