#include "eval/grid.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace ifl::eval {
namespace {

const std::vector<TaskInfo> kCatalogue = {
    {"star", "paper"}, {"pyramid", "paper"}, {"tower-4", "hard"}, {"pyramid-6", "hard"}};

TEST(Grid, SelectsTasksBySuiteOrList) {
  EXPECT_EQ(*SelectTasks("all", kCatalogue),
            (std::vector<std::string>{"star", "pyramid", "tower-4", "pyramid-6"}));
  EXPECT_EQ(*SelectTasks("hard", kCatalogue), (std::vector<std::string>{"tower-4", "pyramid-6"}));
  EXPECT_EQ(*SelectTasks("pyramid,star", kCatalogue),
            (std::vector<std::string>{"pyramid", "star"}));
  auto unknown = SelectTasks("pyramid,tower-5", kCatalogue);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("tower-5"), std::string::npos);
  EXPECT_NE(unknown.error().message.find("tower-4"), std::string::npos);  // lists valid names
  EXPECT_FALSE(SelectTasks("star,star", kCatalogue));
  EXPECT_FALSE(SelectTasks("star,", kCatalogue));
  EXPECT_EQ(SelectTasks("all", PaperTasks())->size(), 10u);
}

TEST(Grid, ParsesSeeds) {
  EXPECT_EQ(*ParseSeeds("1-10"), PaperSeeds());
  EXPECT_EQ(*ParseSeeds("1,3,5"), (std::vector<int>{1, 3, 5}));
  EXPECT_EQ(*ParseSeeds("1-3,7"), (std::vector<int>{1, 2, 3, 7}));
  EXPECT_EQ(*ParseSeeds("4"), (std::vector<int>{4}));
  for (const char* bad : {"", "1,,2", "3-1", "a", "1-", "-2", "1,1", "1-3,2", "1.5"}) {
    EXPECT_FALSE(ParseSeeds(bad)) << bad;
  }
}

TEST(Grid, ParsesShards) {
  auto s = ParseShard("2/4");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 2);
  EXPECT_EQ(s->count, 4);
  for (const char* bad : {"0/4", "5/4", "1/0", "1", "a/b", "1/2/3", "-1/2"}) {
    EXPECT_FALSE(ParseShard(bad)) << bad;
  }
}

TEST(Grid, ParsesNoiseConditions) {
  EXPECT_EQ(*ParsePoseNoise("0.01"), (std::vector<double>{0.01}));
  EXPECT_EQ(*ParsePoseNoise("0,0.005,0.01,0.02"), (std::vector<double>{0, 0.005, 0.01, 0.02}));
  for (const char* bad : {"", "-0.01", "abc", "0.01,0.01", "0.01,", "nan", "inf", "1e400"}) {
    EXPECT_FALSE(ParsePoseNoise(bad)) << bad;
  }
  EXPECT_EQ(*ParseFeedbackNoiseList("incorrect"),
            (std::vector<FeedbackNoise>{FeedbackNoise::kIncorrect}));
  EXPECT_EQ(*ParseFeedbackNoiseList("none,incomplete"),
            (std::vector<FeedbackNoise>{FeedbackNoise::kNone, FeedbackNoise::kIncomplete}));
  auto bad = ParseFeedbackNoiseList("incorrect,wrong");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().ToString().find("wrong"), std::string::npos);
  EXPECT_FALSE(ParseFeedbackNoiseList("incorrect,incorrect"));

  const auto conditions =
      NoiseConditions({0, 0.01}, {FeedbackNoise::kNone, FeedbackNoise::kIncorrect});
  ASSERT_EQ(conditions.size(), 4u);
  EXPECT_TRUE(conditions[0].IsClean());
  EXPECT_EQ(conditions[1].ToString(), "feedback=incorrect");
  EXPECT_EQ(conditions[2].ToString(), "pose=0.01");
  EXPECT_EQ(conditions[3].ToString(), "pose=0.01,feedback=incorrect");
}

TEST(Grid, NoiseConditionReadsFromTheRecordWithLocatedErrors) {
  auto clean = NoiseConditionFromJson(nullptr, "ep.json: /noise");
  ASSERT_TRUE(clean);
  EXPECT_TRUE(clean->IsClean());
  const Json both = {{"pose_sigma", 0.02}, {"feedback", "incomplete"}};
  auto parsed = NoiseConditionFromJson(&both, "ep.json: /noise");
  ASSERT_TRUE(parsed) << parsed.error().ToString();
  EXPECT_EQ(*parsed, (NoiseCondition{0.02, FeedbackNoise::kIncomplete}));
  EXPECT_EQ(NoiseConditionFromJson(&both, "x").value().ToJson(), both);
  for (const Json& bad : {Json{{"pose_sigma", -1.0}}, Json{{"pose_sigma", "0.01"}},
                          Json{{"feedback", "wrong"}}, Json{{"sigma", 0.01}}, Json(3)}) {
    auto r = NoiseConditionFromJson(&bad, "ep.json: /noise");
    ASSERT_FALSE(r) << bad.dump();
    EXPECT_NE(r.error().ToString().find("ep.json: /noise"), std::string::npos)
        << r.error().ToString();
  }
}

TEST(Grid, KeysAreTaskMajor) {
  Grid grid{{"a", "b"}, {"m1", "m2"}, {1, 2}};
  const auto keys = grid.Keys();
  ASSERT_EQ(keys.size(), 8u);
  EXPECT_EQ(keys.front(), (EpisodeKey{"a", "m1", 1}));
  EXPECT_EQ(keys[1], (EpisodeKey{"a", "m1", 2}));
  EXPECT_EQ(keys[2], (EpisodeKey{"a", "m2", 1}));
  EXPECT_EQ(keys.back(), (EpisodeKey{"b", "m2", 2}));

  // Conditions sit between method and seed.
  grid.conditions = {NoiseCondition{}, NoiseCondition{0.01, FeedbackNoise::kNone}};
  const auto noisy = grid.Keys();
  ASSERT_EQ(noisy.size(), 16u);
  ASSERT_EQ(grid.size(), 16u);
  EXPECT_EQ(noisy[1], (EpisodeKey{"a", "m1", 2}));
  EXPECT_EQ(noisy[2], (EpisodeKey{"a", "m1", 1, {0.01, FeedbackNoise::kNone}}));
  EXPECT_EQ(noisy[4], (EpisodeKey{"a", "m2", 1}));
}

// The paper grid: 7 methods × 10 tasks × 10 seeds.
Grid PaperGrid() {
  Grid grid;
  for (const auto& t : PaperTasks()) grid.tasks.push_back(t.name);
  grid.methods = {"instructflow",
                  "proc3s",
                  "cap",
                  "llm3",
                  "instructflow-no-planner",
                  "instructflow-no-constraint",
                  "cap-gaussian"};
  grid.seeds = PaperSeeds();
  return grid;
}

TEST(Grid, ShardsCoverTheGridExactlyOnce) {
  const Grid grid = PaperGrid();
  ASSERT_EQ(grid.size(), 700u);
  const auto all = grid.Keys();
  for (int n : {1, 2, 3, 4, 7, 10, 64}) {
    std::map<EpisodeKey, int> seen;
    std::size_t smallest = all.size(), largest = 0;
    for (int i = 1; i <= n; ++i) {
      const auto part = grid.Keys(Shard{i, n});
      smallest = std::min(smallest, part.size());
      largest = std::max(largest, part.size());
      for (const auto& k : part) ++seen[k];
    }
    ASSERT_EQ(seen.size(), all.size()) << "N=" << n;
    for (const auto& k : all) EXPECT_EQ(seen[k], 1) << k.ToString() << " N=" << n;
    // Statistically balanced: no shard is empty or holds more than twice its share.
    if (n <= 10) {
      EXPECT_GT(smallest, 0u) << "N=" << n;
      EXPECT_LT(largest, 2 * all.size() / n) << "N=" << n;
    }
  }
}

TEST(Grid, ShardsCoverANoisyGridExactlyOnce) {
  // Tables 3 and 4 in one store: clean, three sigmas, two feedback kinds on the paper grid.
  Grid grid = PaperGrid();
  grid.conditions = NoiseConditions({0, 0.005, 0.01, 0.02}, {FeedbackNoise::kNone});
  grid.conditions.push_back({0.0, FeedbackNoise::kIncorrect});
  grid.conditions.push_back({0.0, FeedbackNoise::kIncomplete});
  ASSERT_EQ(grid.size(), 4200u);
  const auto all = grid.Keys();
  for (int n : {1, 3, 8}) {
    std::map<EpisodeKey, int> seen;
    for (int i = 1; i <= n; ++i) {
      const auto part = grid.Keys(Shard{i, n});
      EXPECT_GT(part.size(), 0u);
      EXPECT_LT(part.size(), 2 * all.size() / n) << "N=" << n;
      for (const auto& k : part) ++seen[k];
    }
    ASSERT_EQ(seen.size(), all.size()) << "N=" << n;
    for (const auto& k : all) EXPECT_EQ(seen[k], 1) << k.ToString() << " N=" << n;
  }
}

TEST(Grid, ShardOfAKeyDoesNotDependOnTheRestOfTheGrid) {
  const Grid full = PaperGrid();
  Grid small{{"pyramid"}, {"instructflow"}, {3, 7}};
  for (const auto& key : small.Keys()) {
    for (int i = 1; i <= 4; ++i) {
      const auto big = full.Keys(Shard{i, 4});
      const bool in_big = std::find(big.begin(), big.end(), key) != big.end();
      EXPECT_EQ(Shard({i, 4}).Contains(key), in_big);
    }
  }
  // A fixed value (FNV-1a computed independently): the partition must not change between
  // builds or platforms, or shards run on different machines would overlap.
  EXPECT_EQ((EpisodeKey{"pyramid", "instructflow", 3}).StableHash(), 1860022448782236742ull);
  EXPECT_NE((EpisodeKey{"pyramid", "instructflow", 3}).StableHash(),
            (EpisodeKey{"pyramid", "instructflow", 4}).StableHash());
  EXPECT_NE((EpisodeKey{"ab", "c", 1}).StableHash(), (EpisodeKey{"a", "bc", 1}).StableHash());
  // A noisy condition changes the hash; the clean one keeps the version-1 value above, so
  // shards of stores written before the noise key still line up.
  const EpisodeKey pose{"pyramid", "instructflow", 3, {0.01, FeedbackNoise::kNone}};
  const EpisodeKey wrong{"pyramid", "instructflow", 3, {0.0, FeedbackNoise::kIncorrect}};
  EXPECT_NE(pose.StableHash(), 1860022448782236742ull);
  EXPECT_NE(pose.StableHash(), wrong.StableHash());
  EXPECT_NE(pose.StableHash(),
            (EpisodeKey{"pyramid", "instructflow", 3, {0.02, FeedbackNoise::kNone}}).StableHash());
}

}  // namespace
}  // namespace ifl::eval
