#include <gtest/gtest.h>

#include <cmath>

#include "eval/feedback_noise.h"
#include "eval/pose_noise.h"

namespace ifl::eval {
namespace {

sim::Scene ThreeBlocks() {
  sim::Scene scene;
  for (int i = 0; i < 3; ++i) {
    sim::SceneObject o;
    o.name = "object_" + std::to_string(i);
    o.pose = Pose::FromXyzRpy(-0.1 + 0.1 * i, -0.5, 0.02, 0, 0, 0.3 * i);
    scene.objects.push_back(o);
  }
  sim::Fixture square;
  square.name = "packing_square";
  square.pose = Pose::FromXyzRpy(0, -0.5, 0.0, 0, 0, 0);
  scene.fixtures.push_back(square);
  return scene;
}

TEST(PoseNoise, DeterministicPerSeedAndMovesOnlyObjectPositions) {
  const sim::Scene truth = ThreeBlocks();
  const PoseNoiseOptions options{.sigma = 0.02};
  Rng a(7), b(7), c(8);
  const sim::Scene na = AddPoseNoise(truth, options, a);
  const sim::Scene nb = AddPoseNoise(truth, options, b);
  const sim::Scene nc = AddPoseNoise(truth, options, c);
  ASSERT_EQ(na.objects.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(na.objects[i].pose, nb.objects[i].pose);  // same seed, same noise
    EXPECT_NE(na.objects[i].pose, nc.objects[i].pose);  // another seed, other noise
    EXPECT_NE(na.objects[i].pose.position.x(), truth.objects[i].pose.position.x());
    EXPECT_NE(na.objects[i].pose.position.y(), truth.objects[i].pose.position.y());
    EXPECT_EQ(na.objects[i].pose.position.z(), truth.objects[i].pose.position.z());
    EXPECT_EQ(na.objects[i].pose.orientation.coeffs(), truth.objects[i].pose.orientation.coeffs());
    EXPECT_EQ(na.objects[i].name, truth.objects[i].name);
    // Plausible magnitude: within 6 sigma.
    EXPECT_LT((na.objects[i].pose.position - truth.objects[i].pose.position).norm(), 0.12);
  }
  EXPECT_EQ(na.fixtures[0].pose, truth.fixtures[0].pose);
  // The truth is untouched (the twin keeps simulating it).
  EXPECT_EQ(truth.objects[0].pose, ThreeBlocks().objects[0].pose);
}

TEST(PoseNoise, ZeroSigmaIsIdentityAndSpreadMatchesSigma) {
  const sim::Scene truth = ThreeBlocks();
  Rng rng(1);
  const sim::Scene same = AddPoseNoise(truth, {}, rng);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(same.objects[i].pose, truth.objects[i].pose);
  // Over many draws the sample std of dx is close to sigma.
  double sq = 0.0;
  int n = 0;
  for (int s = 0; s < 400; ++s) {
    Rng r(static_cast<std::uint64_t>(s) + 100);
    const sim::Scene noisy = AddPoseNoise(truth, {.sigma = 0.01}, r);
    for (std::size_t i = 0; i < 3; ++i) {
      const double dx = noisy.objects[i].pose.position.x() - truth.objects[i].pose.position.x();
      sq += dx * dx;
      ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(sq / n), 0.01, 0.001);
  // z and yaw move only when asked.
  Rng r(3);
  const sim::Scene all =
      AddPoseNoise(truth, {.sigma = 0.01, .perturb_z = true, .yaw_sigma = 0.1}, r);
  EXPECT_NE(all.objects[0].pose.position.z(), truth.objects[0].pose.position.z());
  EXPECT_GT(AngleBetween(all.objects[0].pose.orientation, truth.objects[0].pose.orientation), 0.0);
}

constexpr std::string_view kFeedback =
    "250 occurrences: Step 0, Action pick, Violation: [Twin] Collision detected between "
    "object_5 object gripper finger\n"
    "3 occurrences: Step 2, Action place, Violation: [Twin] object_5 collides with object_2";

const std::vector<std::string> kIds = {"object_0", "object_1", "object_2",
                                       "object_3", "object_4", "object_5"};

TEST(FeedbackNoise, IncorrectSwapsIdsConsistentlyAndDeterministically) {
  const FeedbackNoiseOptions options{FeedbackNoise::kIncorrect, 1.0};
  Rng a(11), b(11);
  const std::string na = ApplyFeedbackNoise(kFeedback, options, kIds, a);
  const std::string nb = ApplyFeedbackNoise(kFeedback, options, kIds, b);
  EXPECT_EQ(na, nb);
  EXPECT_NE(na, kFeedback);
  // Structure kept, only ids differ; object_5 and object_2 are both replaced.
  EXPECT_NE(na.find("250 occurrences: Step 0, Action pick, Violation: [Twin] Collision detected "
                    "between object_"),
            std::string::npos);
  EXPECT_EQ(na.find("object_5"), std::string::npos) << na;
  EXPECT_EQ(na.find("with object_2"), std::string::npos) << na;
  // Consistent: the id that replaced object_5 on line 1 replaces it on line 2 too.
  const auto first = na.find("between ") + 8;
  const std::string wrong5 = na.substr(first, na.find(' ', first) - first);
  EXPECT_NE(na.find("[Twin] " + wrong5 + " collides with"), std::string::npos) << na;
  // Different seeds eventually give different corruptions.
  bool differs = false;
  for (std::uint64_t s = 12; s < 30 && !differs; ++s) {
    Rng r(s);
    differs = ApplyFeedbackNoise(kFeedback, options, kIds, r) != na;
  }
  EXPECT_TRUE(differs);
}

TEST(FeedbackNoise, IncorrectWithASingleKnownIdInventsAnother) {
  Rng rng(1);
  const std::string out = ApplyFeedbackNoise("Violation: [Twin] object_3 fell",
                                             {FeedbackNoise::kIncorrect, 1.0}, {}, rng);
  EXPECT_EQ(out, "Violation: [Twin] object_4 fell");
}

TEST(FeedbackNoise, IncompleteDropsIdsOrCauses) {
  const FeedbackNoiseOptions options{FeedbackNoise::kIncomplete, 1.0};
  int ids_dropped = 0, causes_dropped = 0;
  for (std::uint64_t s = 0; s < 40; ++s) {
    Rng r(s), again(s);
    const std::string out = ApplyFeedbackNoise(kFeedback, options, kIds, r);
    EXPECT_EQ(out, ApplyFeedbackNoise(kFeedback, options, kIds, again));
    const auto nl = out.find('\n');
    ASSERT_NE(nl, std::string::npos);
    const std::string line = out.substr(0, nl);
    // The header survives every corruption.
    EXPECT_TRUE(line.starts_with("250 occurrences: Step 0, Action pick, Violation: [Twin]"))
        << line;
    if (line ==
        "250 occurrences: Step 0, Action pick, Violation: [Twin] Collision detected "
        "between [unknown] object gripper finger") {
      ++ids_dropped;
    } else if (line ==
               "250 occurrences: Step 0, Action pick, Violation: [Twin] (cause not "
               "reported)") {
      ++causes_dropped;
    } else {
      ADD_FAILURE() << "unexpected line: " << line;
    }
  }
  EXPECT_GT(ids_dropped, 5);
  EXPECT_GT(causes_dropped, 5);
}

TEST(FeedbackNoise, RateZeroAndNoneKeepTheText) {
  Rng r(5);
  EXPECT_EQ(ApplyFeedbackNoise(kFeedback, {FeedbackNoise::kNone, 1.0}, kIds, r), kFeedback);
  EXPECT_EQ(ApplyFeedbackNoise(kFeedback, {FeedbackNoise::kIncorrect, 0.0}, kIds, r), kFeedback);
  EXPECT_EQ(ApplyFeedbackNoise(kFeedback, {FeedbackNoise::kIncomplete, 0.0}, kIds, r), kFeedback);
  EXPECT_EQ(*ParseFeedbackNoise("incomplete"), FeedbackNoise::kIncomplete);
  EXPECT_FALSE(ParseFeedbackNoise("noisy"));
}

}  // namespace
}  // namespace ifl::eval
