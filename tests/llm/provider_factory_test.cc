// MakeProvider and spec parsing: bad specs, spec precedence, the decorator chain (cache,
// record, accounting) and the concurrency limit.
#include "llm/provider_factory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/concurrency_limit.h"
#include "fake_openai_server.h"
#include "llm/limited_provider.h"
#include "llm/transcript.h"
#include "test_util.h"

namespace ifl::llm {
namespace {

using testing::CountingProvider;
using testing::FakeOpenAiServer;
using testing::FreshDir;
using ::testing::HasSubstr;

TEST(ProviderSpec, ParsesEveryForm) {
  auto openai = ParseProviderSpec("openai:meta-llama/Llama-3.1-8B@http://127.0.0.1:8000/v1");
  ASSERT_TRUE(openai.has_value());
  EXPECT_EQ(openai->kind, "openai");
  EXPECT_EQ(openai->model, "meta-llama/Llama-3.1-8B");
  EXPECT_EQ(openai->base_url, "http://127.0.0.1:8000/v1");
  EXPECT_EQ(ParseProviderSpec("openai:gpt-4o")->base_url, kDefaultOpenAiBaseUrl);
  EXPECT_EQ(ParseProviderSpec("openai:qwen2.5:7b@http://localhost:11434/v1")->model, "qwen2.5:7b");
  auto record = ParseProviderSpec("record:runs/a.jsonl=openai:gpt-4o@https://x.org/v1");
  ASSERT_TRUE(record.has_value());
  EXPECT_EQ(record->argument, "runs/a.jsonl");
  EXPECT_EQ(record->inner, "openai:gpt-4o@https://x.org/v1");
  EXPECT_EQ(ParseProviderSpec("command:python3 agent.py --fast")->argument,
            "python3 agent.py --fast");
}

TEST(ProviderSpec, BadSpecsGiveClearErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"gpt-4o", "expected openai:MODEL[@BASE_URL]"},
      {"anthropic:claude", "unknown provider 'anthropic'"},
      {"openai:", "the model name is empty"},
      {"openai:m@", "the base URL after '@' is empty"},
      {"record:file.jsonl", "record needs a file and the spec it wraps"},
      {"replay:", "replay needs a transcript file"},
      {"exchange:", "exchange needs a directory"},
  };
  for (const auto& [spec, expected] : cases) {
    auto parsed = MakeProvider(spec, {});
    ASSERT_FALSE(parsed.has_value()) << spec;
    EXPECT_EQ(parsed.error().code, ErrorCode::kInvalidArgument) << spec;
    EXPECT_THAT(parsed.error().message, HasSubstr("bad LLM spec '" + spec + "'"));
    EXPECT_THAT(parsed.error().message, HasSubstr(expected)) << spec;
  }
  auto missing = MakeProvider("replay:/nonexistent/t.jsonl", {});
  ASSERT_FALSE(missing.has_value());
  EXPECT_THAT(missing.error().ToString(), HasSubstr("/nonexistent/t.jsonl"));
  ProviderOptions no_cache;
  no_cache.cache = false;
  auto bad_url = MakeProvider("openai:m@ftp://127.0.0.1/v1", no_cache);
  ASSERT_FALSE(bad_url.has_value());
  EXPECT_THAT(bad_url.error().message, HasSubstr("not an http(s) URL"));
}

TEST(ResolveSpec, CommandLineThenEnvironmentThenConfig) {
  ::setenv("INSTRUCTFLOW_LLM", "replay:env.jsonl", 1);
  EXPECT_EQ(*ResolveSpec("replay:cli.jsonl", "replay:cfg.jsonl"), "replay:cli.jsonl");
  EXPECT_EQ(*ResolveSpec("", "replay:cfg.jsonl"), "replay:env.jsonl");
  ::unsetenv("INSTRUCTFLOW_LLM");
  EXPECT_EQ(*ResolveSpec("", "replay:cfg.jsonl"), "replay:cfg.jsonl");
  auto none = ResolveSpec("", "");
  ASSERT_FALSE(none.has_value());
  EXPECT_THAT(none.error().message, HasSubstr("--llm"));
  EXPECT_THAT(none.error().message, HasSubstr("INSTRUCTFLOW_LLM"));
}

TEST(MakeProvider, OpenAiChainCachesRecordsAndAccounts) {
  const auto dir = FreshDir("factory");
  FakeOpenAiServer server;
  ProviderOptions options;
  options.cache_path = dir / "cache.sqlite";
  options.accounting = std::make_shared<Accounting>();
  options.max_concurrency = 2;
  const std::string spec =
      "record:" + (dir / "t.jsonl").string() + "=openai:fake-model@" + server.base_url();
  auto provider = MakeProvider(spec, options);
  ASSERT_TRUE(provider.has_value()) << provider.error().ToString();
  ChatOptions planner;
  planner.role = "planner";
  planner.episode = "e1";
  auto a = (*provider)->Chat({Message::User("goal")}, planner);
  auto b = (*provider)->Chat({Message::User("goal")}, planner);  // cache hit
  ASSERT_TRUE(a.has_value() && b.has_value());
  EXPECT_EQ(a->text, "echo: goal");
  EXPECT_FALSE(a->cached);
  EXPECT_TRUE(b->cached);
  EXPECT_EQ(server.received().size(), 1u);
  // The cached answer is recorded too: the transcript replays the whole run.
  auto entries = ReadTranscript(dir / "t.jsonl");
  ASSERT_TRUE(entries.has_value());
  EXPECT_EQ(entries->size(), 2u);
  const CallStats stats = options.accounting->For("e1", "planner");
  EXPECT_EQ(stats.calls, 2);
  EXPECT_EQ(stats.cached, 1);
  EXPECT_EQ(stats.prompt_tokens, 11);  // the cached call cost none

  // --no-cache: the same spec without the cache layer goes to the server each time.
  options.cache = false;
  auto uncached = MakeProvider("openai:fake-model@" + server.base_url(), options);
  ASSERT_TRUE(uncached.has_value());
  EXPECT_FALSE((*uncached)->Chat({Message::User("goal")}, planner)->cached);
  EXPECT_EQ(server.received().size(), 2u);

  // Replay of the transcript gives the same answers without any server.
  auto replay = MakeProvider("replay:" + (dir / "t.jsonl").string(), {});
  ASSERT_TRUE(replay.has_value());
  EXPECT_EQ((*replay)->Chat({Message::User("goal")}, {})->text, "echo: goal");
}

TEST(Accounting, SplitsByRoleAndEpisodeAndCountsFailures) {
  auto global = std::make_shared<Accounting>();
  auto inner = std::make_shared<CountingProvider>();
  AccountedProvider provider(inner, global);
  Accounting episode2;
  ChatOptions planner, coder, coder2;
  planner.role = "planner", planner.episode = "e1";
  coder.role = "codegen", coder.episode = "e1";
  coder2.role = "codegen", coder2.episode = "e2", coder2.accounting = &episode2;
  provider.Chat({Message::User("a")}, planner);
  provider.Chat({Message::User("b")}, coder);
  provider.Chat({Message::User("c")}, coder);
  provider.Chat({Message::User("d")}, coder2);
  const auto by_role = global->ByRole();
  EXPECT_EQ(by_role.at("planner").calls, 1);
  EXPECT_EQ(by_role.at("codegen").calls, 3);
  EXPECT_EQ(by_role.at("codegen").completion_tokens, 9);
  EXPECT_EQ(global->ByEpisode().at("e1").calls, 3);
  EXPECT_EQ(global->Total().prompt_tokens, 20);
  EXPECT_DOUBLE_EQ(global->Total().latency_ms, 8.0);
  EXPECT_EQ(episode2.Total().calls, 1);  // the per-episode object saw only its call
  EXPECT_EQ(global->ToJson()["by_role"]["planner"]["calls"], 1);

  auto failing =
      std::make_shared<AccountedProvider>(std::make_shared<CommandProvider>("exit 1"), global);
  EXPECT_FALSE(failing->Chat({Message::User("x")}, planner).has_value());
  EXPECT_EQ(global->For("e1", "planner").failures, 1);
  EXPECT_EQ(global->For("e1", "planner").calls, 1);
}

// Blocks every call until released, to observe how many are inside at once.
class GateProvider final : public Provider {
 public:
  Result<ChatResponse> Chat(const std::vector<Message>& messages, const ChatOptions&) override {
    std::unique_lock lock(mutex_);
    ++inside_;
    cv_.notify_all();
    cv_.wait(lock, [&] { return open_; });
    --inside_;
    ChatResponse response;
    response.text = messages.back().text;
    return response;
  }
  std::string Model() const override { return "gate"; }
  std::string Describe() const override { return "gate"; }
  void WaitInside(int n) {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [&] { return inside_ >= n; });
  }
  void Open() {
    std::lock_guard lock(mutex_);
    open_ = true;
    cv_.notify_all();
  }
  int inside() {
    std::lock_guard lock(mutex_);
    return inside_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  int inside_ = 0;
  bool open_ = false;
};

TEST(LimitedProvider, NeverLetsMoreThanTheLimitIn) {
  auto gate = std::make_shared<GateProvider>();
  LimitedProvider limited(gate, 2);
  std::vector<std::thread> threads;
  std::vector<std::string> answers(6);
  for (int i = 0; i < 6; ++i) {
    threads.emplace_back(
        [&, i] { answers[i] = limited.Chat({Message::User(std::to_string(i))}, {})->text; });
  }
  gate->WaitInside(2);
  EXPECT_EQ(gate->inside(), 2);  // the other four wait at the limit
  gate->Open();
  for (auto& t : threads) t.join();
  EXPECT_EQ(limited.limit().peak(), 2);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(answers[i], std::to_string(i));
}

// The bench runner's case: one core ConcurrencyLimit shared by the providers of all
// episodes caps the calls in flight across all of them.
TEST(LimitedProvider, ProvidersSharingOneLimitTogetherStayUnderIt) {
  ConcurrencyLimit shared(2);
  auto gate_a = std::make_shared<GateProvider>();
  auto gate_b = std::make_shared<GateProvider>();
  LimitedProvider a(gate_a, shared);
  LimitedProvider b(gate_b, shared);
  EXPECT_EQ(&a.limit(), &shared);
  std::vector<std::thread> threads;
  for (int i = 0; i < 6; ++i) {
    LimitedProvider& provider = i % 2 == 0 ? a : b;
    threads.emplace_back([&provider, i] {
      EXPECT_TRUE(provider.Chat({Message::User(std::to_string(i))}, {}).has_value());
    });
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((shared.waiting() < 4 || gate_a->inside() + gate_b->inside() < 2) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // room for a wrong third entry
  EXPECT_EQ(gate_a->inside() + gate_b->inside(), 2);
  EXPECT_EQ(shared.waiting(), 4);
  gate_a->Open();
  gate_b->Open();
  for (auto& t : threads) t.join();
  EXPECT_EQ(shared.peak(), 2);
  EXPECT_EQ(shared.waiting(), 0);
}

}  // namespace
}  // namespace ifl::llm
