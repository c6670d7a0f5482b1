// record: then replay: (byte-identical answers), strict and lenient replay, and the
// diagnostics of a replay miss.
#include "llm/transcript.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "fake_openai_server.h"
#include "llm/openai_provider.h"
#include "llm/record_provider.h"
#include "llm/replay_provider.h"
#include "test_util.h"

namespace ifl::llm {
namespace {

using testing::CountingProvider;
using testing::FakeOpenAiServer;
using testing::FreshDir;
using ::testing::HasSubstr;

std::vector<Message> Conversation(const std::string& last) {
  return {Message::System("You are a planner."), Message::User("Goal: stack A on B."),
          Message::Assistant("Plan: pick A, place on B."), Message::User(last)};
}

TEST(RecordReplay, ReplayReproducesRecordedAnswersByteForByte) {
  const auto dir = FreshDir("transcript");
  const auto file = dir / "run.jsonl";
  FakeOpenAiServer server;
  // Answers with quotes, unicode, newlines, trailing spaces and a tab must survive.
  const std::vector<std::string> answers = {
      "def gen_plan(state):\n    return [(\"pick\", 'A')]  \n", "Ünïcødé → ✓\tand \\ back", ""};
  for (const auto& a : answers) server.Push(200, FakeOpenAiServer::CompletionBody(a));
  auto live = OpenAiProvider::Create("fake-model", server.base_url());
  ASSERT_TRUE(live.has_value());
  RecordProvider recorder(std::shared_ptr<Provider>(std::move(*live)), file);
  std::vector<ChatResponse> recorded;
  for (int i = 0; i < 3; ++i) {
    ChatOptions options;
    options.role = "codegen";
    options.seed = i;
    auto r = recorder.Chat(Conversation("step " + std::to_string(i)), options);
    ASSERT_TRUE(r.has_value()) << r.error().ToString();
    recorded.push_back(*r);
  }
  auto replay = ReplayProvider::Open(file);
  ASSERT_TRUE(replay.has_value()) << replay.error().ToString();
  EXPECT_EQ((*replay)->size(), 3u);
  for (int i = 2; i >= 0; --i) {  // order of asking does not matter
    ChatOptions options;
    options.seed = i;
    auto r = (*replay)->Chat(Conversation("step " + std::to_string(i)), options);
    ASSERT_TRUE(r.has_value()) << r.error().ToString();
    EXPECT_EQ(r->text, answers[i]);
    EXPECT_EQ(r->text, recorded[i].text);
    EXPECT_EQ(r->usage, recorded[i].usage);
    EXPECT_EQ(r->model, recorded[i].model);
    EXPECT_TRUE(r->cached);
  }
  EXPECT_EQ(server.received().size(), 3u);
}

TEST(RecordReplay, TranscriptLinesAreSelfContainedJson) {
  const auto file = FreshDir("transcript") / "t.jsonl";
  CountingProvider inner("m1");
  RecordProvider recorder(std::shared_ptr<Provider>(&inner, [](Provider*) {}), file);
  ChatOptions options;
  options.role = "planner";
  options.episode = "blocks/3";
  ASSERT_TRUE(recorder.Chat({Message::User("hello")}, options).has_value());
  auto text = ReadFile(file);
  ASSERT_TRUE(text.has_value());
  ASSERT_EQ(std::count(text->begin(), text->end(), '\n'), 1);
  auto json = ParseJson(*text, "t");
  ASSERT_TRUE(json.has_value());
  EXPECT_EQ((*json)["request"]["model"], "m1");
  EXPECT_EQ((*json)["request"]["messages"][0]["content"], "hello");
  EXPECT_EQ((*json)["request"]["options"]["temperature"], 0.0);
  EXPECT_EQ((*json)["response"]["text"], "m1 says: hello#1");
  EXPECT_EQ((*json)["response"]["usage"]["total_tokens"], 8);
  EXPECT_EQ((*json)["role"], "planner");
  EXPECT_EQ((*json)["episode"], "blocks/3");
}

TEST(Replay, StrictMissShowsTheClosestLineAndTheDifferingMessage) {
  const auto file = FreshDir("transcript") / "t.jsonl";
  CountingProvider inner;
  RecordProvider recorder(std::shared_ptr<Provider>(&inner, [](Provider*) {}), file);
  ASSERT_TRUE(recorder.Chat({Message::User("unrelated")}, {}).has_value());
  ASSERT_TRUE(recorder.Chat(Conversation("Now place C on A."), {}).has_value());
  auto replay = ReplayProvider::Open(file);
  ASSERT_TRUE(replay.has_value());
  auto miss = (*replay)->Chat(Conversation("Now place D on A."), {});
  ASSERT_FALSE(miss.has_value());
  EXPECT_EQ(miss.error().code, ErrorCode::kNotFound);
  const std::string m = miss.error().message;
  EXPECT_THAT(m, HasSubstr("replay miss"));
  EXPECT_THAT(m, HasSubstr("t.jsonl:2"));  // the closest recorded line
  EXPECT_THAT(m, HasSubstr("message 3 (user) differs at character 10"));
  EXPECT_THAT(m, HasSubstr("Now place D on A."));
  EXPECT_THAT(m, HasSubstr("Now place C on A."));
}

TEST(Replay, StrictMissOnOptionsAndLength) {
  const auto file = FreshDir("transcript") / "t.jsonl";
  CountingProvider inner;
  RecordProvider recorder(std::shared_ptr<Provider>(&inner, [](Provider*) {}), file);
  ChatOptions seeded;
  seeded.seed = 1;
  ASSERT_TRUE(recorder.Chat(Conversation("x"), seeded).has_value());
  auto strict = ReplayProvider::Open(file);
  ASSERT_TRUE(strict.has_value());
  auto options_miss = (*strict)->Chat(Conversation("x"), {});
  ASSERT_FALSE(options_miss.has_value());
  EXPECT_THAT(options_miss.error().message, HasSubstr("options"));
  EXPECT_THAT(options_miss.error().message, HasSubstr("\"seed\":1"));
  auto shorter = Conversation("x");
  shorter.pop_back();
  auto length_miss = (*strict)->Chat(shorter, seeded);
  ASSERT_FALSE(length_miss.has_value());
  EXPECT_THAT(length_miss.error().message,
              HasSubstr("the request has 3 messages, the recorded one 4"));

  // Lenient replay matches the messages alone.
  auto lenient = ReplayProvider::Open(file, /*strict=*/false);
  ASSERT_TRUE(lenient.has_value());
  auto hit = (*lenient)->Chat(Conversation("x"), {});
  ASSERT_TRUE(hit.has_value()) << hit.error().ToString();
  EXPECT_EQ(hit->text, "counting says: x#1");
}

TEST(Replay, RepeatedRequestsGetTheirAnswersInOrderThenTheLast) {
  const auto file = FreshDir("transcript") / "t.jsonl";
  CountingProvider inner;
  RecordProvider recorder(std::shared_ptr<Provider>(&inner, [](Provider*) {}), file);
  ChatOptions hot;
  hot.temperature = 0.8;
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(recorder.Chat({Message::User("sample")}, hot));
  auto replay = ReplayProvider::Open(file);
  ASSERT_TRUE(replay.has_value());
  EXPECT_EQ((*replay)->Chat({Message::User("sample")}, hot)->text, "counting says: sample#1");
  EXPECT_EQ((*replay)->Chat({Message::User("sample")}, hot)->text, "counting says: sample#2");
  EXPECT_EQ((*replay)->Chat({Message::User("sample")}, hot)->text, "counting says: sample#2");
}

TEST(Replay, HandWrittenTranscriptWithIntegerTemperatureMatches) {
  const auto file = FreshDir("transcript") / "t.jsonl";
  std::ofstream(file)
      << R"({"response":{"text":"yes"},"request":{"options":{"temperature":0},"messages":[{"content":"ok?","role":"user"}],"model":"m"}})"
      << "\n\n";
  auto replay = ReplayProvider::Open(file);
  ASSERT_TRUE(replay.has_value()) << replay.error().ToString();
  auto r = (*replay)->Chat({Message::User("ok?")}, {});
  ASSERT_TRUE(r.has_value()) << r.error().ToString();
  EXPECT_EQ(r->text, "yes");
  EXPECT_EQ(r->finish_reason, "unknown");
  EXPECT_FALSE(r->usage.reported);
}

TEST(Replay, MalformedLineIsLocated) {
  const auto file = FreshDir("transcript") / "t.jsonl";
  std::ofstream(file)
      << R"({"request":{"model":"m","messages":[]},"response":{"text":"a"}})"
      << "\n"
      << R"({"request":{"model":"m","messages":[{"role":"robot","content":"x"}]},"response":{"text":"a"}})"
      << "\n";
  auto replay = ReplayProvider::Open(file);
  ASSERT_FALSE(replay.has_value());
  EXPECT_THAT(replay.error().ToString(), HasSubstr("t.jsonl:2"));
  EXPECT_THAT(replay.error().ToString(), HasSubstr("unknown role 'robot'"));
}

// fuzz/transcript crash-fecb11a4: a number beyond a double ("messages": 888888e888888888888888)
// made nlohmann's parser throw out_of_range through ReadTranscript (core/json.cc now catches it).
TEST(TranscriptRead, NumberBeyondADoubleIsALocatedError) {
  const auto file = FreshDir("transcript") / "t.jsonl";
  std::ofstream(file) << R"({"request":{"model":"m","messages":[]},"response":{"text":"a"}})"
                      << "\n"
                      << R"({"request":{"messages":888888e888888888888888},"response":{}})"
                      << "\n";
  auto entries = ReadTranscript(file);
  ASSERT_FALSE(entries.has_value());
  EXPECT_THAT(entries.error().ToString(), HasSubstr("t.jsonl:2:1:24"));
  EXPECT_THAT(entries.error().ToString(), HasSubstr("number overflow"));
}

// Fields of the wrong type or beyond their integer's range, each one line of its own: they threw
// nlohmann's type_error through ReadTranscript ("role", "finish_reason", "total_tokens") or
// converted a double out of range with undefined behaviour ("max_tokens", "seed",
// "prompt_tokens"; found while writing fuzz/transcript, confirmed by running it on them).
TEST(TranscriptRead, MistypedAndOutOfRangeFieldsAreLocatedErrors) {
  const std::string request = R"("request":{"model":"m","messages":[])";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{" + request + R"(},"response":{"text":"a"},"role":5})", "'role' has the wrong type"},
      {"{" + request + R"(},"response":{"text":"a"},"episode":[]})",
       "'episode' has the wrong type"},
      {"{" + request + R"(},"response":{"text":"a","finish_reason":5}})",
       "'finish_reason' has the wrong type"},
      {"{" + request +
           R"(},"response":{"text":"a","usage":{"prompt_tokens":1,"completion_tokens":2,"total_tokens":"x"}}})",
       "'total_tokens' has the wrong type"},
      {"{" + request +
           R"(},"response":{"text":"a","usage":{"prompt_tokens":1e30,"completion_tokens":2}}})",
       "'prompt_tokens' is out of range (1e+30)"},
      {"{" + request + R"(,"options":{"max_tokens":1e30}},"response":{"text":"a"}})",
       "'max_tokens' is out of range"},
      {"{" + request + R"(,"options":{"max_tokens":4294967296}},"response":{"text":"a"}})",
       "'max_tokens' is out of range"},
      {"{" + request + R"(,"options":{"seed":-1e300}},"response":{"text":"a"}})",
       "'seed' is out of range"},
  };
  const auto file = FreshDir("transcript") / "t.jsonl";
  for (const auto& [line, message] : cases) {
    std::ofstream(file) << line << "\n";
    auto entries = ReadTranscript(file);
    ASSERT_FALSE(entries.has_value()) << line;
    EXPECT_THAT(entries.error().ToString(), HasSubstr("t.jsonl:1")) << line;
    EXPECT_THAT(entries.error().ToString(), HasSubstr(message)) << line;
  }
  // Well-typed values in range still read.
  std::ofstream(file)
      << "{" << request << R"(,"options":{"seed":-7,"max_tokens":2.0}},"response":{"text":"a",)"
      << R"("finish_reason":"stop","usage":{"prompt_tokens":1,"completion_tokens":2,)"
      << R"("total_tokens":3}},"role":"planner","episode":"e1"})"
      << "\n";
  auto entries = ReadTranscript(file);
  ASSERT_TRUE(entries.has_value()) << entries.error().ToString();
  ASSERT_EQ(entries->size(), 1u);
  EXPECT_EQ((*entries)[0].role, "planner");
  EXPECT_EQ((*entries)[0].episode, "e1");
  EXPECT_EQ((*entries)[0].response.finish_reason, "stop");
  EXPECT_EQ((*entries)[0].response.usage.total_tokens, 3);
  EXPECT_EQ((*entries)[0].request["options"]["seed"], -7);
  EXPECT_EQ((*entries)[0].request["options"]["max_tokens"], 2);
}

}  // namespace
}  // namespace ifl::llm
