// A results store records the configuration of its runs (the options that change results and
// are not in the episode key); a run or a merge of another configuration is refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <tuple>
#include <vector>

#include "eval/results_store.h"
#include "test_records.h"

namespace ifl::eval {
namespace {

using ::testing::HasSubstr;
using testing::SyntheticRecord;
using testing::TempDir;

const Json kConfig = {
    {"llm", "openai:gpt-4o"}, {"budget", 0}, {"max_rounds", 5}, {"version", "0.1.0"}};

Json With(std::string key, Json value) {
  Json c = kConfig;
  c[key] = std::move(value);
  return c;
}

TEST(StoreConfiguration, AStoreTakesTheFirstRunsConfigurationAndRefusesAnother) {
  TempDir dir;
  auto store = ResultsStore::Open(dir.path() / "r.sqlite");
  ASSERT_TRUE(store);
  EXPECT_FALSE(store->Configuration()->has_value());
  ASSERT_TRUE(AdoptConfiguration(*store, kConfig, StoreConfigMode::kMatch));
  EXPECT_EQ(**store->Configuration(), kConfig);
  ASSERT_TRUE(store->InsertRecord(SyntheticRecord({"unstack", "instructflow", 1})));
  // the same configuration again: fine
  EXPECT_TRUE(AdoptConfiguration(*store, kConfig, StoreConfigMode::kMatch));
  // another model: refused, naming the option and both values
  auto other =
      AdoptConfiguration(*store, With("llm", "openai:gpt-4o-mini"), StoreConfigMode::kMatch);
  ASSERT_FALSE(other);
  EXPECT_THAT(other.error().message,
              HasSubstr("llm: the store has \"openai:gpt-4o\", this run \"openai:gpt-4o-mini\""));
  EXPECT_EQ(other.error().ToString().find('\n'), std::string::npos);
  EXPECT_FALSE(AdoptConfiguration(*store, With("budget", 40), StoreConfigMode::kMatch));
  EXPECT_FALSE(AdoptConfiguration(*store, With("budget", 40), StoreConfigMode::kExtend));
  // new: refused, the store holds an episode
  auto fresh = AdoptConfiguration(*store, kConfig, StoreConfigMode::kNew);
  ASSERT_FALSE(fresh);
  EXPECT_THAT(fresh.error().message, HasSubstr("already holds 1 episode"));
  // reopened, the configuration is still there
  auto reopened = ResultsStore::Open(dir.path() / "r.sqlite", /*read_only=*/true);
  ASSERT_TRUE(reopened);
  EXPECT_EQ(**reopened->Configuration(), kConfig);
}

TEST(StoreConfiguration, ExtendAddsOptionsTheStoreDoesNotRecordYet) {
  TempDir dir;
  auto store = ResultsStore::Open(dir.path() / "r.sqlite");
  ASSERT_TRUE(store);
  ASSERT_TRUE(AdoptConfiguration(*store, kConfig, StoreConfigMode::kMatch));
  ASSERT_TRUE(store->InsertRecord(SyntheticRecord({"unstack", "instructflow", 1})));
  const Json newer = With("sampler", "rejection");
  auto match = AdoptConfiguration(*store, newer, StoreConfigMode::kMatch);
  ASSERT_FALSE(match);
  EXPECT_THAT(match.error().message, HasSubstr("--store-config extend"));
  ASSERT_TRUE(AdoptConfiguration(*store, newer, StoreConfigMode::kExtend));
  EXPECT_EQ(**store->Configuration(), newer);
  EXPECT_TRUE(AdoptConfiguration(*store, newer, StoreConfigMode::kMatch));
}

TEST(StoreConfiguration, EpisodesWithoutARecordedConfigurationNeedExtend) {
  TempDir dir;
  auto store = ResultsStore::Open(dir.path() / "old.sqlite");
  ASSERT_TRUE(store);
  ASSERT_TRUE(store->InsertRecord(SyntheticRecord({"unstack", "instructflow", 1})));
  auto refused = AdoptConfiguration(*store, kConfig, StoreConfigMode::kMatch);
  ASSERT_FALSE(refused);
  EXPECT_THAT(refused.error().message, HasSubstr("written before stores recorded"));
  ASSERT_TRUE(AdoptConfiguration(*store, kConfig, StoreConfigMode::kExtend));
  EXPECT_EQ(**store->Configuration(), kConfig);
  EXPECT_EQ(ParseStoreConfigMode("extend").value(), StoreConfigMode::kExtend);
  EXPECT_FALSE(ParseStoreConfigMode("replace"));
}

TEST(StoreConfiguration, MergeRefusesStoresOfDifferentConfigurationsAndWritesNothing) {
  TempDir dir;
  const auto a = dir.path() / "a.sqlite";
  const auto b = dir.path() / "b.sqlite";
  const auto c = dir.path() / "c.sqlite";
  using Store = std::tuple<std::filesystem::path, Json, int>;
  for (const auto& [path, config, seed] :
       std::vector<Store>{{a, kConfig, 1}, {b, kConfig, 2}, {c, With("budget", 40), 3}}) {
    auto s = ResultsStore::Open(path);
    ASSERT_TRUE(s);
    ASSERT_TRUE(AdoptConfiguration(*s, config, StoreConfigMode::kMatch));
    ASSERT_TRUE(s->InsertRecord(SyntheticRecord({"unstack", "instructflow", seed})));
  }
  auto refused = MergeStores(dir.path() / "abc.sqlite", {a, b, c});
  ASSERT_FALSE(refused);
  EXPECT_THAT(refused.error().message, HasSubstr("different configurations"));
  EXPECT_THAT(refused.error().message, HasSubstr("budget: the first has 0, the second 40"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "abc.sqlite"));
  auto merged = MergeStores(dir.path() / "ab.sqlite", {a, b});
  ASSERT_TRUE(merged) << merged.error().ToString();
  EXPECT_EQ(merged->inserted, 2);
  auto out = ResultsStore::Open(dir.path() / "ab.sqlite", /*read_only=*/true);
  EXPECT_EQ(**out->Configuration(), kConfig);
  // an existing output of another configuration is refused too
  EXPECT_FALSE(MergeStores(dir.path() / "ab.sqlite", {c}));
}

}  // namespace
}  // namespace ifl::eval
