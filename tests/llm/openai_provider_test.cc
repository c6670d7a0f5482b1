// OpenAiProvider against the in-process fake server: success, retries (429 with
// Retry-After, 500), timeouts, garbage bodies and the immediate 400/401/404 errors.
#include "llm/openai_provider.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "fake_openai_server.h"

namespace ifl::llm {
namespace {

using ::testing::ElementsAre;
using testing::FakeOpenAiServer;
using ::testing::HasSubstr;

// Options whose waits are recorded instead of slept.
OpenAiOptions FastOptions(std::vector<std::chrono::milliseconds>* waits) {
  OpenAiOptions options;
  options.api_key_env = "IFL_TEST_LLM_KEY";
  options.retry.max_retries = 3;
  options.retry.initial_backoff = std::chrono::milliseconds(5);
  options.retry.max_backoff = std::chrono::milliseconds(40);
  options.request_timeout = std::chrono::milliseconds(5000);
  options.sleep = [waits](std::chrono::milliseconds d) {
    if (waits) waits->push_back(d);
  };
  return options;
}

std::unique_ptr<OpenAiProvider> Client(const FakeOpenAiServer& server, OpenAiOptions options) {
  auto client = OpenAiProvider::Create("fake-model", server.base_url(), std::move(options));
  EXPECT_TRUE(client.has_value()) << client.error().ToString();
  return std::move(*client);
}

TEST(OpenAiProvider, ReturnsTextUsageModelAndFinishReason) {
  FakeOpenAiServer server;
  server.Push(200, FakeOpenAiServer::CompletionBody("def gen_plan(): pass", true, "served-as"));
  ::setenv("IFL_TEST_LLM_KEY", "sk-test-123", 1);
  auto client = Client(server, FastOptions(nullptr));
  ChatOptions options;
  options.seed = 42;
  options.max_tokens = 256;
  auto response = client->Chat(
      {Message::System("You write code."), Message::User("Stack the blocks.")}, options);
  ::unsetenv("IFL_TEST_LLM_KEY");
  ASSERT_TRUE(response.has_value()) << response.error().ToString();
  EXPECT_EQ(response->text, "def gen_plan(): pass");
  EXPECT_EQ(response->model, "served-as");
  EXPECT_EQ(response->finish_reason, "stop");
  EXPECT_TRUE(response->usage.reported);
  EXPECT_EQ(response->usage.prompt_tokens, 11);
  EXPECT_EQ(response->usage.completion_tokens, 7);
  EXPECT_EQ(response->attempts, 1);
  EXPECT_GT(response->latency_ms, 0.0);

  const auto received = server.received();
  ASSERT_EQ(received.size(), 1u);
  const Json& body = received[0].body;
  EXPECT_EQ(received[0].authorization, "Bearer sk-test-123");
  EXPECT_EQ(body["model"], "fake-model");
  EXPECT_EQ(body["temperature"], 0.0);
  EXPECT_EQ(body["seed"], 42);
  EXPECT_EQ(body["max_tokens"], 256);
  EXPECT_EQ(body["messages"][0]["role"], "system");
  EXPECT_EQ(body["messages"][1]["content"], "Stack the blocks.");
}

TEST(OpenAiProvider, SendsImagesAsDataUrls) {
  FakeOpenAiServer server;
  auto client = Client(server, FastOptions(nullptr));
  const std::string png = EncodeBase64("\x89PNG\r\n");
  auto response = client->Chat({Message::User("What is on the table?", {{"image/png", png}})}, {});
  ASSERT_TRUE(response.has_value()) << response.error().ToString();
  const Json content = server.received().at(0).body["messages"][0]["content"];
  ASSERT_TRUE(content.is_array());
  EXPECT_EQ(content[0]["type"], "text");
  EXPECT_EQ(content[1]["type"], "image_url");
  EXPECT_EQ(content[1]["image_url"]["url"], "data:image/png;base64," + png);
  EXPECT_EQ(png, "iVBORw0K");
}

TEST(OpenAiProvider, MissingUsageAndModelAreToleratedNotInvented) {
  FakeOpenAiServer server;
  // llama.cpp / mock-llm style: no usage, no model, null finish_reason.
  server.Push(200, R"({"choices":[{"message":{"role":"assistant","content":"ok"},)"
                   R"("finish_reason":null}]})");
  auto response = Client(server, FastOptions(nullptr))->Chat({Message::User("hi")}, {});
  ASSERT_TRUE(response.has_value()) << response.error().ToString();
  EXPECT_EQ(response->text, "ok");
  EXPECT_FALSE(response->usage.reported);
  EXPECT_EQ(response->usage.total_tokens, 0);
  EXPECT_EQ(response->model, "fake-model");
  EXPECT_EQ(response->finish_reason, "unknown");
}

TEST(OpenAiProvider, NullContentCutByLengthIsEmptyText) {
  FakeOpenAiServer server;
  server.Push(200,
              R"({"model":"m","choices":[{"message":{"role":"assistant","content":null},)"
              R"("finish_reason":"length"}],"usage":{"prompt_tokens":3,"completion_tokens":0}})");
  auto response = Client(server, FastOptions(nullptr))->Chat({Message::User("hi")}, {});
  ASSERT_TRUE(response.has_value()) << response.error().ToString();
  EXPECT_EQ(response->text, "");
  EXPECT_EQ(response->finish_reason, "length");
  EXPECT_EQ(response->usage.total_tokens, 3);
}

TEST(OpenAiProvider, Retries429HonouringRetryAfterThenSucceeds) {
  FakeOpenAiServer server;
  server.Push(429, R"({"error":{"message":"Rate limit reached"}})", {{"Retry-After", "7"}});
  server.Push(200, FakeOpenAiServer::CompletionBody("after the wait"));
  std::vector<std::chrono::milliseconds> waits;
  auto response = Client(server, FastOptions(&waits))->Chat({Message::User("hi")}, {});
  ASSERT_TRUE(response.has_value()) << response.error().ToString();
  EXPECT_EQ(response->text, "after the wait");
  EXPECT_EQ(response->attempts, 2);
  // Retry-After (7 s) outweighs the 5 ms backoff.
  EXPECT_THAT(waits, ElementsAre(std::chrono::milliseconds(7000)));
  EXPECT_EQ(server.received().size(), 2u);
}

TEST(OpenAiProvider, Retries5xxWithExponentialBackoff) {
  FakeOpenAiServer server;
  server.Push(500, "internal error");
  server.Push(503, R"({"object":"error","message":"engine loading"})");
  server.Push(502, "");
  server.Push(200, FakeOpenAiServer::CompletionBody("finally"));
  std::vector<std::chrono::milliseconds> waits;
  auto response = Client(server, FastOptions(&waits))->Chat({Message::User("hi")}, {});
  ASSERT_TRUE(response.has_value()) << response.error().ToString();
  EXPECT_EQ(response->text, "finally");
  EXPECT_EQ(response->attempts, 4);
  using ms = std::chrono::milliseconds;
  EXPECT_THAT(waits, ElementsAre(ms(5), ms(10), ms(20)));
}

TEST(OpenAiProvider, GivesUpAfterMaxRetriesWithTheLastCause) {
  FakeOpenAiServer server;
  for (int i = 0; i < 4; ++i) server.Push(500, R"({"error":"model crashed"})");
  std::vector<std::chrono::milliseconds> waits;
  auto response = Client(server, FastOptions(&waits))->Chat({Message::User("hi")}, {});
  ASSERT_FALSE(response.has_value());
  EXPECT_EQ(response.error().code, ErrorCode::kUnavailable);
  EXPECT_THAT(response.error().message, HasSubstr("gave up after 4 attempts"));
  EXPECT_THAT(response.error().message, HasSubstr("HTTP 500"));
  EXPECT_THAT(response.error().message, HasSubstr("model crashed"));
  using ms = std::chrono::milliseconds;
  EXPECT_THAT(waits, ElementsAre(ms(5), ms(10), ms(20)));
}

TEST(OpenAiProvider, TimeoutIsReportedAsTimeout) {
  FakeOpenAiServer server;
  server.Push(200, FakeOpenAiServer::CompletionBody("too late"), {},
              std::chrono::milliseconds(1500));
  auto options = FastOptions(nullptr);
  options.request_timeout = std::chrono::milliseconds(100);
  options.retry.max_retries = 0;
  auto response = Client(server, options)->Chat({Message::User("hi")}, {});
  ASSERT_FALSE(response.has_value());
  EXPECT_EQ(response.error().code, ErrorCode::kTimeout);
  EXPECT_THAT(response.error().message, HasSubstr("timed out"));
}

TEST(OpenAiProvider, TimeoutIsRetriedLikeANetworkError) {
  FakeOpenAiServer server;
  server.Push(200, FakeOpenAiServer::CompletionBody("too late"), {},
              std::chrono::milliseconds(1500));
  server.Push(200, FakeOpenAiServer::CompletionBody("in time"));
  auto options = FastOptions(nullptr);
  options.request_timeout = std::chrono::milliseconds(300);
  auto response = Client(server, options)->Chat({Message::User("hi")}, {});
  ASSERT_TRUE(response.has_value()) << response.error().ToString();
  EXPECT_EQ(response->text, "in time");
  EXPECT_EQ(response->attempts, 2);
}

TEST(OpenAiProvider, GarbageBodyIsAParseErrorShowingTheBody) {
  FakeOpenAiServer server;
  server.Push(200, "<html>502 Bad Gateway</html>");
  auto response = Client(server, FastOptions(nullptr))->Chat({Message::User("hi")}, {});
  ASSERT_FALSE(response.has_value());
  EXPECT_EQ(response.error().code, ErrorCode::kParse);
  EXPECT_THAT(response.error().message, HasSubstr("not JSON"));
  EXPECT_THAT(response.error().message, HasSubstr("<html>502 Bad Gateway"));
  EXPECT_EQ(server.received().size(), 1u);  // not retried
}

TEST(OpenAiProvider, JsonWithoutChoicesIsAParseError) {
  FakeOpenAiServer server;
  server.Push(200, R"({"id":"x"})");
  auto response = Client(server, FastOptions(nullptr))->Chat({Message::User("hi")}, {});
  ASSERT_FALSE(response.has_value());
  EXPECT_EQ(response.error().code, ErrorCode::kParse);
  EXPECT_THAT(response.error().message, HasSubstr("choices"));
}

TEST(OpenAiProvider, Unauthorized401FailsAtOnceNamingTheKeyVariable) {
  FakeOpenAiServer server;
  server.Push(401,
              R"({"error":{"message":"Incorrect API key provided","code":"invalid_api_key"}})");
  std::vector<std::chrono::milliseconds> waits;
  auto response = Client(server, FastOptions(&waits))->Chat({Message::User("hi")}, {});
  ASSERT_FALSE(response.has_value());
  EXPECT_EQ(response.error().code, ErrorCode::kRejected);
  EXPECT_THAT(response.error().message, HasSubstr("HTTP 401"));
  EXPECT_THAT(response.error().message, HasSubstr("Incorrect API key provided"));
  EXPECT_THAT(response.error().message, HasSubstr("$IFL_TEST_LLM_KEY"));
  EXPECT_TRUE(waits.empty());
  EXPECT_EQ(server.received().size(), 1u);
}

TEST(OpenAiProvider, BadRequest400NamesTheServersReason) {
  FakeOpenAiServer server;
  server.Push(400, R"({"error":{"message":"This model's maximum context length is 8192 tokens"}})");
  auto response = Client(server, FastOptions(nullptr))->Chat({Message::User("hi")}, {});
  ASSERT_FALSE(response.has_value());
  EXPECT_EQ(response.error().code, ErrorCode::kInvalidArgument);
  EXPECT_THAT(response.error().message, HasSubstr("HTTP 400"));
  EXPECT_THAT(response.error().message, HasSubstr("maximum context length is 8192"));
  EXPECT_EQ(server.received().size(), 1u);
}

TEST(OpenAiProvider, NotFound404NamesTheModel) {
  FakeOpenAiServer server;
  server.Push(404, R"({"error":"model \"fake-model\" not found, try pulling it first"})");
  auto response = Client(server, FastOptions(nullptr))->Chat({Message::User("hi")}, {});
  ASSERT_FALSE(response.has_value());
  EXPECT_EQ(response.error().code, ErrorCode::kNotFound);
  EXPECT_THAT(response.error().message, HasSubstr("model 'fake-model'"));
  EXPECT_THAT(response.error().message, HasSubstr("try pulling it first"));
  EXPECT_EQ(server.received().size(), 1u);
}

TEST(OpenAiProvider, UnreachableServerIsUnavailableAfterRetries) {
  int port = 0;
  {
    FakeOpenAiServer server;  // learn a free port, then close it
    port = server.port();
  }
  std::vector<std::chrono::milliseconds> waits;
  auto options = FastOptions(&waits);
  options.retry.max_retries = 1;
  auto client =
      OpenAiProvider::Create("m", "http://127.0.0.1:" + std::to_string(port) + "/v1", options);
  ASSERT_TRUE(client.has_value());
  auto response = (*client)->Chat({Message::User("hi")}, {});
  ASSERT_FALSE(response.has_value());
  EXPECT_EQ(response.error().code, ErrorCode::kUnavailable);
  EXPECT_THAT(response.error().message, HasSubstr("could not be reached"));
  EXPECT_EQ(waits.size(), 1u);
}

TEST(OpenAiProvider, RefusesPlainHttpToOtherHostsAndMissingKeys) {
  auto http = OpenAiProvider::Create("m", "http://example.com/v1");
  ASSERT_FALSE(http.has_value());
  EXPECT_THAT(http.error().message, HasSubstr("plain HTTP is only allowed to localhost"));

  OpenAiOptions options;
  options.api_key_env = "IFL_TEST_SURELY_UNSET_KEY";
  auto no_key = OpenAiProvider::Create("m", "https://api.example.com/v1", options);
  ASSERT_FALSE(no_key.has_value());
  EXPECT_THAT(no_key.error().message, HasSubstr("$IFL_TEST_SURELY_UNSET_KEY"));

  auto bad = OpenAiProvider::Create("m", "api.openai.com");
  ASSERT_FALSE(bad.has_value());
  EXPECT_THAT(bad.error().message, HasSubstr("not an http(s) URL"));
}

TEST(OpenAiProvider, UrlWithoutPathGetsV1) {
  auto client = OpenAiProvider::Create("llama3:8b", "http://localhost:11434/");
  ASSERT_TRUE(client.has_value());
  EXPECT_EQ((*client)->Describe(), "openai:llama3:8b@http://localhost:11434/v1");
}

TEST(ParseChatCompletion, AcceptsContentAsListOfParts) {
  auto response = ParseChatCompletion(
      R"({"choices":[{"message":{"content":[{"type":"text","text":"a"},{"type":"text","text":"b"}]},"finish_reason":"stop"}]})",
      "m");
  ASSERT_TRUE(response.has_value()) << response.error().ToString();
  EXPECT_EQ(response->text, "ab");
}

TEST(ParseChatCompletion, ErrorObjectInA200IsRejected) {
  auto response = ParseChatCompletion(R"({"error":{"message":"overloaded"}})", "m");
  ASSERT_FALSE(response.has_value());
  EXPECT_EQ(response.error().code, ErrorCode::kRejected);
  EXPECT_THAT(response.error().message, HasSubstr("overloaded"));
}

}  // namespace
}  // namespace ifl::llm
