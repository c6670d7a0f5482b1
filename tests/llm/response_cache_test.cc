// The SQLite cache: hit and miss, what is (not) cached, persistence across opens, and the
// SHA-256 key hash.
#include "llm/response_cache.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "llm/sha256.h"
#include "test_util.h"

namespace ifl::llm {
namespace {

using testing::CountingProvider;
using testing::FreshDir;

TEST(Sha256, MatchesFipsVectors) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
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
