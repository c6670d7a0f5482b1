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

TEST(Grid, KeysAreTaskMajor) {
  Grid grid{{"a", "b"}, {"m1", "m2"}, {1, 2}};
  const auto keys = grid.Keys();
  ASSERT_EQ(keys.size(), 8u);
  EXPECT_EQ(keys.front(), (EpisodeKey{"a", "m1", 1}));
  EXPECT_EQ(keys[1], (EpisodeKey{"a", "m1", 2}));
  EXPECT_EQ(keys[2], (EpisodeKey{"a", "m2", 1}));
  EXPECT_EQ(keys.back(), (EpisodeKey{"b", "m2", 2}));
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
}

}  // namespace
}  // namespace ifl::eval
