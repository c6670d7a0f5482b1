// The SQLite cache: hit and miss, what is (not) cached, persistence across opens, and keys
// unchanged from existing caches.
#include "llm/response_cache.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_util.h"

namespace ifl::llm {
namespace {

using testing::CountingProvider;
using testing::FreshDir;

// Keys written by earlier builds (the hand-written SHA-256, before OpenSSL) must stay the
// same, or every existing cache misses: these two were computed by that implementation and
// agree with coreutils' sha256sum of the key text.
TEST(ResponseCache, KeysAreThoseOfExistingCaches) {
  ChatOptions options;
  options.seed = 7;
  options.max_tokens = 256;
  options.stop = {"```"};
  options.role = "codegen";  // a tag: not part of the key
  EXPECT_EQ(ResponseCache::Key("openai:gpt-4o@http://127.0.0.1:8000/v1", "gpt-4o",
                               {Message::System("You write robot programs."),
                                Message::User("Stack the red block on the blue block.")},
                               options),
            "f2562c33c5d3a8fe59457f01b33678888dd72e0a851810bfb4c7d550b89bb965");
  EXPECT_EQ(ResponseCache::Key("replay:x.jsonl", "m", {Message::User("plan")}, {}),
            "809b08e1d0912d5c38064a592f7e84914e2ff1f1228e9c131837dec3899e5e95");
}

TEST(CachingProvider, SecondIdenticalCallIsAHitAndDifferentOnesMiss) {
  const auto dir = FreshDir("cache");
  auto cache = ResponseCache::Open(dir / "c.sqlite");
  ASSERT_TRUE(cache.has_value()) << cache.error().ToString();
  auto inner = std::make_shared<CountingProvider>();
  CachingProvider cached(inner, *cache);

  auto first = cached.Chat({Message::User("plan")}, {});
  ASSERT_TRUE(first.has_value());
  EXPECT_FALSE(first->cached);
  auto second = cached.Chat({Message::User("plan")}, {});
  ASSERT_TRUE(second.has_value());
  EXPECT_TRUE(second->cached);
  EXPECT_EQ(second->text, first->text);
  EXPECT_EQ(second->usage, first->usage);
  EXPECT_EQ(inner->calls(), 1);
  EXPECT_EQ(cached.hits(), 1);
  EXPECT_EQ(cached.misses(), 1);

  ChatOptions seeded;
  seeded.seed = 9;  // an option is part of the key
  EXPECT_FALSE(cached.Chat({Message::User("plan")}, seeded)->cached);
  EXPECT_FALSE(cached.Chat({Message::User("plan!")}, {})->cached);
  EXPECT_EQ(inner->calls(), 3);
  // Tags are not part of the key.
  ChatOptions tagged;
  tagged.role = "planner";
  EXPECT_TRUE(cached.Chat({Message::User("plan")}, tagged)->cached);
  EXPECT_EQ(*(*cache)->Size(), 3);
}

TEST(CachingProvider, NonZeroTemperatureAndOptOutAreNotCached) {
  const auto dir = FreshDir("cache");
  auto cache = ResponseCache::Open(dir / "c.sqlite");
  ASSERT_TRUE(cache.has_value());
  auto inner = std::make_shared<CountingProvider>();
  CachingProvider cached(inner, *cache);
  ChatOptions hot;
  hot.temperature = 0.7;
  auto a = cached.Chat({Message::User("x")}, hot);
  auto b = cached.Chat({Message::User("x")}, hot);
  EXPECT_NE(a->text, b->text);
  ChatOptions off;
  off.use_cache = false;
  cached.Chat({Message::User("y")}, off);
  cached.Chat({Message::User("y")}, off);
  EXPECT_EQ(inner->calls(), 4);
  EXPECT_EQ(*(*cache)->Size(), 0);
}

TEST(CachingProvider, EntriesPersistAcrossOpensAndAreKeyedByProvider) {
  const auto path = FreshDir("cache") / "sub" / "c.sqlite";
  std::string first_text;
  {
    auto cache = ResponseCache::Open(path);
    ASSERT_TRUE(cache.has_value());
    CachingProvider cached(std::make_shared<CountingProvider>("m"), *cache);
    first_text = cached.Chat({Message::User("q")}, {})->text;
  }
  auto cache = ResponseCache::Open(path);
  ASSERT_TRUE(cache.has_value());
  auto inner = std::make_shared<CountingProvider>("m");
  CachingProvider same(inner, *cache);
  auto again = same.Chat({Message::User("q")}, {});
  EXPECT_TRUE(again->cached);
  EXPECT_EQ(again->text, first_text);
  EXPECT_EQ(inner->calls(), 0);
  auto other = std::make_shared<CountingProvider>("other-model");
  CachingProvider different(other, *cache);
  EXPECT_FALSE(different.Chat({Message::User("q")}, {})->cached);
}

TEST(ResponseCache, UnopenablePathIsAnIoError) {
  const auto dir = FreshDir("cache");
  auto cache = ResponseCache::Open(dir);  // a directory, not a file
  ASSERT_FALSE(cache.has_value());
  EXPECT_EQ(cache.error().code, ErrorCode::kIo);
}

}  // namespace
}  // namespace ifl::llm
