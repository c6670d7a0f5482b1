#include "core/action.h"

#include <gtest/gtest.h>

namespace ifl {
namespace {

TEST(ActionTest, JsonRoundTrip) {
  const Plan plan = {Action{"pick", {0.05, -0.4, 0.02}},
                     Action{"place", {std::string("object_2"), Pose::FromXyzRpy(0, 0, 0.005, 3.14159, 0, 1.0),
                                      Pose::FromXyzRpy(0.1, -0.5, 0.02, 0, 0, 0)}}};
  auto back = PlanFromJson(ToJson(plan), "plan");
  ASSERT_TRUE(back) << back.error().ToString();
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ((*back)[0], plan[0]);
  const Pose& p = std::get<Pose>((*back)[1].params[1]);
  EXPECT_NEAR(p.position.z(), 0.005, 1e-12);
  EXPECT_LT(AngleBetween(p.orientation, std::get<Pose>(plan[1].params[1]).orientation), 1e-9);
}

TEST(ActionTest, MalformedParamIsLocated) {
  auto j = ParseJson(R"({"plan": [{"name": "pick", "params": [0.1, [1, 2], 0.2]}]})", "p");
  ASSERT_TRUE(j);
  auto plan = PlanFromJson(*j, "plan.json");
  ASSERT_FALSE(plan);
  EXPECT_EQ(plan.error().where, "plan.json.plan[0].params[1]");
}

TEST(ActionTest, ToStringIsReadable) {
  EXPECT_EQ((Action{"pick", {0.05, -0.4, 0.02}}).ToString(), "pick([0.05, -0.4, 0.02])");
}

}  // namespace
}  // namespace ifl
