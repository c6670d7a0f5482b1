#include "ccsp/parameter_sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ifl::ccsp {
namespace {

using program::ContinuousSampler;
using program::DiscreteSampler;
using program::GraspSampler;
using program::ParameterDomain;

TEST(ParameterSamplingTest, GraspIsTopDownInTheObjectFrame) {
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const Pose g = DrawTopDownGrasp(rng);
    EXPECT_LE(std::abs(g.position.x()), kGraspHalfExtent);
    EXPECT_LE(std::abs(g.position.y()), kGraspHalfExtent);
    EXPECT_NEAR(g.position.z(), 0.005, 1e-12);
    // the gripper approach axis (local z) points down
    EXPECT_NEAR((g.orientation * Vec3::UnitZ()).z(), -1.0, 1e-9);
  }
}

TEST(ParameterSamplingTest, DrawsWithinEachSampler) {
  const ParameterDomain domain{{"x", ContinuousSampler{0.1, 0.2}},
                               {"name", DiscreteSampler{{std::string("a"), std::string("b")}}},
                               {"fixed", ContinuousSampler{0.5, 0.5}},
                               {"grasp", GraspSampler{}}};
  Rng rng(11);
  int a_count = 0;
  for (int i = 0; i < 500; ++i) {
    const program::ParameterVector v = DrawParameters(domain, rng);
    ASSERT_EQ(v.size(), 4u);
    const double x = std::get<double>(v[0]);
    EXPECT_GE(x, 0.1);
    EXPECT_LT(x, 0.2);
    const std::string& n = std::get<std::string>(v[1]);
    EXPECT_TRUE(n == "a" || n == "b");
    a_count += n == "a";
    EXPECT_EQ(std::get<double>(v[2]), 0.5);
    EXPECT_TRUE(std::holds_alternative<Pose>(v[3]));
  }
  EXPECT_GT(a_count, 150);
  EXPECT_LT(a_count, 350);
}

TEST(ParameterSamplingTest, SameRngSameValues) {
  const ParameterDomain domain{{"x", ContinuousSampler{-1, 1}}, {"g", GraspSampler{}}};
  Rng a = Rng::Derive({1, 2, 3});
  Rng b = Rng::Derive({1, 2, 3});
  EXPECT_EQ(DrawParameters(domain, a), DrawParameters(domain, b));
}

TEST(ParameterSamplingTest, ValidateDomainLocatesProblems) {
  auto empty = ValidateDomain({{"obj", DiscreteSampler{}}});
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.error().where, "gen_domain[obj]");
  auto reversed = ValidateDomain({{"x", ContinuousSampler{1.0, 0.0}}});
  ASSERT_FALSE(reversed);
  EXPECT_NE(reversed.error().message.find("greater than max"), std::string::npos);
  EXPECT_FALSE(ValidateDomain({{"x", ContinuousSampler{0, 1}}, {"x", ContinuousSampler{0, 1}}}));
  EXPECT_FALSE(ValidateDomain({{"x", ContinuousSampler{0, std::numbers::pi / 0.0}}}));
  EXPECT_TRUE(ValidateDomain({{"x", ContinuousSampler{0, 1}}, {"g", GraspSampler{}}}));
  // finite bounds whose width overflows would make every draw inf or nan
  auto wide = ValidateDomain({{"x", ContinuousSampler{-1e308, 1e308}}});
  ASSERT_FALSE(wide);
  EXPECT_EQ(wide.error().where, "gen_domain[x]");
  EXPECT_NE(wide.error().message.find("too wide"), std::string::npos) << wide.error().message;
  EXPECT_TRUE(ValidateDomain({{"x", ContinuousSampler{-1e307, 1e307}}}));
}

}  // namespace
}  // namespace ifl::ccsp
