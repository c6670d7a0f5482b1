// Computed failure diagnostics: support overlap, and the collision neighbourhood text.
#include "agents/failure_diagnostics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace ifl::agents {
namespace {

using ::testing::HasSubstr;

sim::Scene Stack() {
  sim::Scene s;
  s.objects.push_back({"object_4",
                       sim::ObjectKind::kBlock,
                       "green",
                       {},
                       Pose::FromXyzRpy(0.1, -0.5, 0.02, 0, 0, 0)});
  s.objects.push_back({"object_5",
                       sim::ObjectKind::kBlock,
                       "teal",
                       {},
                       Pose::FromXyzRpy(0.1, -0.5, 0.06, 0, 0, 0)});
  s.objects.push_back({"object_8",
                       sim::ObjectKind::kBlock,
                       "red",
                       {},
                       Pose::FromXyzRpy(0.15, -0.5, 0.02, 0, 0, 0)});
  return s;
}

TEST(FailureDiagnostics, SupportOverlap) {
  const sim::Scene s = Stack();
  EXPECT_DOUBLE_EQ(SupportOverlap(s, Vec3(0.1, -0.5, 0.06)), 1.0);
  EXPECT_NEAR(SupportOverlap(s, Vec3(0.12, -0.5, 0.06)), 0.5 + 0.25,
              1e-9);  // half on 4, quarter on 8
  EXPECT_NEAR(SupportOverlap(s, Vec3(0.0, -0.5, 0.06)), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(SupportOverlap(s, Vec3(0.0, -0.6, 0.02)), 1.0);  // the table
}

TEST(FailureDiagnostics, CollisionNamesTargetStackAndNeighbours) {
  const sim::Scene s = Stack();
  FailureContext c;
  c.kind = FailureKind::kInfeasible;
  Violation v{ViolationKind::kCollision,
              "[Twin] Collision detected between object_5 object gripper finger",
              {"object_5", "gripper finger"},
              {{"penetration", 0.003}}};
  c.examples.push_back({{Action{"pick", {0.1, -0.5, 0.02}}}, 0, {v}});
  const std::string d = ComputeDiagnostics(&s, c);
  EXPECT_THAT(d, HasSubstr("Failing step 0: pick"));
  EXPECT_THAT(d, HasSubstr("object_5 (initially at [0.100, -0.500, 0.060]) is 0.000 m from the "
                           "target point in xy, +0.040 m in z"));
  EXPECT_THAT(d, HasSubstr("the target point is 0.000 m from the centre of object_4"));
  EXPECT_THAT(
      d, HasSubstr("objects stacked on object_4: object_5 (z 0.060, 0.040 m above the target)"));
  EXPECT_THAT(d, HasSubstr("object_8 (0.050 m away in xy"));
  EXPECT_THAT(d, HasSubstr("penetration depth 0.0030 m"));
}

TEST(FailureDiagnostics, InstabilityAndParameterRanges) {
  const sim::Scene s = Stack();
  FailureContext c;
  c.kind = FailureKind::kInfeasible;
  Violation v{ViolationKind::kUnstablePlacement,
              "Unstable placement",
              {},
              {{"drift", 0.07}, {"threshold", 0.04}}};
  c.examples.push_back({{Action{"place", {0.13, -0.5, 0.06}}}, 0, {v}});
  ccsp::CcspStatistics st;
  st.samples = 10;
  st.violating = 10;
  ccsp::ParameterSummary p;
  p.name = "x_offset";
  p.failing.count = 10;
  p.failing.numeric = ccsp::SummariseNumbers({0.01, 0.02, 0.03});
  ccsp::ValueSummary mode;
  mode.count = 4;
  mode.numeric = ccsp::SummariseNumbers({0.02, 0.03});
  p.by_mode.emplace_back("Step 1, Action place, Violation: Unstable placement", mode);
  st.parameters.push_back(p);
  c.statistics = &st;
  const std::string d = ComputeDiagnostics(&s, c);
  EXPECT_THAT(d, HasSubstr("drifted 0.070 m after release (threshold 0.040)"));
  EXPECT_THAT(
      d, HasSubstr("footprint overlap with the blocks below the place point: 75%"));  // 0.25 + 0.5
  EXPECT_THAT(d, HasSubstr("x_offset: failing: 10 samples, min 0.010"));
  EXPECT_THAT(d, HasSubstr("passing: no samples"));
  EXPECT_THAT(d, HasSubstr("samples with \"Step 1, Action place, Violation: Unstable placement\": "
                           "4 samples, min 0.020"));
}

}  // namespace
}  // namespace ifl::agents
