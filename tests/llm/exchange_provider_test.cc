// exchange:DIR round trips with a helper thread playing the model, the error file, the
// timeout and numbering across sessions; and command:CMD.
#include "llm/exchange_provider.h"

#include <fmt/core.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "llm/command_provider.h"
#include "test_util.h"

namespace ifl::llm {
namespace {

using testing::FreshDir;
using ::testing::HasSubstr;

ExchangeOptions Fast() {
  ExchangeOptions options;
  options.poll_interval = std::chrono::milliseconds(5);
  options.timeout = std::chrono::seconds(30);
  return options;
}

// Waits for `path` to appear (the helper's side of the protocol).
bool WaitFor(const std::filesystem::path& path) {
  for (int i = 0; i < 6000 && !std::filesystem::exists(path); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return std::filesystem::exists(path);
}

TEST(ExchangeProvider, RoundTripWithAHelperThreadAnswering) {
  const auto dir = FreshDir("exchange");
  auto provider = ExchangeProvider::Open(dir, Fast());
  ASSERT_TRUE(provider.has_value()) << provider.error().ToString();
  Json seen_request;
  std::string seen_prompt;
  std::thread agent([&] {
    for (int n = 1; n <= 2; ++n) {
      const std::string stem = ExchangeProvider::Stem(n);
      ASSERT_TRUE(WaitFor(dir / (stem + ".request.json")));
      auto request = ReadJsonFile(dir / (stem + ".request.json"));
      ASSERT_TRUE(request.has_value());
      if (n == 1) {
        seen_request = *request;
        seen_prompt = *ReadFile(dir / (stem + ".prompt.md"));
      }
      const std::string last = (*request)["messages"].back()["content"];
      std::ofstream(dir / (stem + ".response.md.tmp")) << "answer to " << last << "\n";
      std::filesystem::rename(dir / (stem + ".response.md.tmp"), dir / (stem + ".response.md"));
    }
  });
  ChatOptions options;
  options.role = "planner";
  options.episode = "blocks/1";
  auto announced = std::make_shared<std::vector<std::string>>();
  auto told = Fast();
  told.on_wait = [announced](const std::string& line) { announced->push_back(line); };
  provider = ExchangeProvider::Open(dir, told);
  ASSERT_TRUE(provider.has_value());
  auto a =
      (*provider)->Chat({Message::System("Be brief."), Message::User("first ```x```")}, options);
  auto b = (*provider)->Chat({Message::User("second")}, {});
  agent.join();
  ASSERT_TRUE(a.has_value()) << a.error().ToString();
  ASSERT_TRUE(b.has_value()) << b.error().ToString();
  EXPECT_EQ(a->text, "answer to first ```x```");  // one trailing newline dropped
  EXPECT_EQ(b->text, "answer to second");
  EXPECT_EQ(a->finish_reason, "stop");
  EXPECT_EQ(seen_request["id"], "0001");
  EXPECT_EQ(seen_request["role"], "planner");
  EXPECT_EQ(seen_request["response_file"], "0001.response.md");
  EXPECT_EQ(seen_request["messages"][0]["role"], "system");
  EXPECT_THAT(seen_prompt, HasSubstr("## Message 0 (system)"));
  EXPECT_THAT(seen_prompt, HasSubstr("Be brief."));
  EXPECT_THAT(seen_prompt, HasSubstr("````text\nfirst ```x```\n````"));  // longer fence
  EXPECT_THAT(seen_prompt, HasSubstr("0001.response.md"));
  // Said once per request (not per poll): where it waits and for which file.
  ASSERT_EQ(announced->size(), 2u);
  EXPECT_THAT((*announced)[0], HasSubstr("waiting for " + (dir / "0001.response.md").string()));
  EXPECT_THAT((*announced)[0], HasSubstr("0001.prompt.md"));
  EXPECT_THAT((*announced)[1], HasSubstr("0002.response.md"));
}

TEST(ExchangeProvider, ImagesAreWrittenAsFilesBesideTheRequest) {
  const auto dir = FreshDir("exchange-images");
  auto provider = ExchangeProvider::Open(dir, Fast());
  ASSERT_TRUE(provider.has_value()) << provider.error().ToString();
  // Two distinct byte strings standing in for PNG files (the exchange does not decode them).
  const std::string before = std::string("\x89PNG\r\n\x1a\n", 8) + "before-bytes";
  const std::string after = std::string("\x89PNG\r\n\x1a\n", 8) + "after!";
  Json seen_request;
  std::string seen_prompt, seen_before, seen_after;
  std::thread agent([&] {
    ASSERT_TRUE(WaitFor(dir / "0001.request.json"));
    seen_request = *ReadJsonFile(dir / "0001.request.json");
    seen_prompt = *ReadFile(dir / "0001.prompt.md");
    seen_before = *ReadFile(dir / "0001.message-1.image-0.png");
    seen_after = *ReadFile(dir / "0001.message-1.image-1.png");
    std::ofstream(dir / "0001.response.md") << "seen\n";
  });
  auto a = (*provider)->Chat(
      {Message::System("Judge."),
       Message::User("Before and after:",
                     {{"image/png", EncodeBase64(before)}, {"image/png", EncodeBase64(after)}})},
      {});
  agent.join();
  ASSERT_TRUE(a.has_value()) << a.error().ToString();
  EXPECT_EQ(seen_before, before);
  EXPECT_EQ(seen_after, after);
  EXPECT_EQ(seen_request["messages"][1]["images"][0]["file"], "0001.message-1.image-0.png");
  EXPECT_EQ(seen_request["messages"][1]["images"][1]["data"], EncodeBase64(after));
  EXPECT_THAT(seen_prompt, HasSubstr("decoded: `0001.message-1.image-1.png`"));
}

TEST(Base64, DecodeInvertsEncodeAndRejectsGarbage) {
  for (const std::string& bytes : {std::string(), std::string("a"), std::string("ab"),
                                   std::string("abc"), std::string("\x00\xff\x10\x80", 4)}) {
    auto back = DecodeBase64(EncodeBase64(bytes));
    ASSERT_TRUE(back.has_value()) << back.error().ToString();
    EXPECT_EQ(*back, bytes);
  }
  EXPECT_FALSE(DecodeBase64("ab$d").has_value());
  EXPECT_FALSE(DecodeBase64("abcde").has_value());
}

TEST(ExchangeProvider, ErrorFileFailsTheCallAndTimeoutIsReported) {
  const auto dir = FreshDir("exchange");
  auto options = Fast();
  auto provider = ExchangeProvider::Open(dir, options);
  ASSERT_TRUE(provider.has_value());
  std::thread agent([&] {
    ASSERT_TRUE(WaitFor(dir / "0001.request.json"));
    std::ofstream(dir / "0001.error.md") << "I cannot plan this.";
  });
  auto refused = (*provider)->Chat({Message::User("impossible")}, {});
  agent.join();
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().code, ErrorCode::kRejected);
  EXPECT_THAT(refused.error().message, HasSubstr("I cannot plan this."));

  options.timeout = std::chrono::milliseconds(30);
  auto impatient = ExchangeProvider::Open(dir, options);
  ASSERT_TRUE(impatient.has_value());
  auto late = (*impatient)->Chat({Message::User("anyone?")}, {});
  ASSERT_FALSE(late.has_value());
  EXPECT_EQ(late.error().code, ErrorCode::kTimeout);
  // Numbering continued after the first session's 0001.
  EXPECT_THAT(late.error().message, HasSubstr("0002.response.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "0002.request.json"));
}

// fuzz/exchange_response: an answer that is not UTF-8 (a 0x92 byte) was returned as the reply,
// and the transcript or episode record writing it as JSON threw nlohmann's type_error 316. The
// reader now refuses it (and an error file likewise), naming the file and the byte.
TEST(ExchangeProvider, AnswerThatIsNotUtf8IsALocatedError) {
  const std::vector<std::pair<std::string, bool>> answers = {
      {"plan: \x92 done", false},        {"cut \xE2\x88", false},
      {"overlong \xC0\xAF", false},      {"surrogate \xED\xA0\x80", false},
      {"above \xF4\x90\x80\x80", false}, {"ok \xE2\x88\xA7 \xCE\xB4 \xF0\x9F\x98\x80\n", true}};
  for (const auto& [answer, valid] : answers) {
    for (const char* file : {"0001.response.md", "0001.error.md"}) {
      const auto dir = FreshDir("exchange");
      auto provider = ExchangeProvider::Open(dir, Fast());
      ASSERT_TRUE(provider.has_value());
      std::ofstream(dir / file, std::ios::binary) << answer;  // there before the request
      auto r = (*provider)->Chat({Message::User("plan")}, {});
      const bool is_response = std::string_view(file) == "0001.response.md";
      if (valid && is_response) {
        ASSERT_TRUE(r.has_value()) << r.error().ToString();
        EXPECT_EQ(r->text, answer.substr(0, answer.size() - 1));
        continue;
      }
      ASSERT_FALSE(r.has_value()) << answer;
      if (valid) {
        EXPECT_EQ(r.error().code, ErrorCode::kRejected);
        continue;
      }
      EXPECT_EQ(r.error().code, ErrorCode::kParse) << answer;
      EXPECT_THAT(r.error().ToString(), HasSubstr(file)) << answer;
      EXPECT_THAT(r.error().message, HasSubstr("not valid UTF-8")) << answer;
    }
  }
}

// Two providers opened on one directory before either asked (the planner and the judge of one
// run both use `exchange:DIR`): every request gets its own number and each caller the answer
// to its own request; no request file is overwritten.
TEST(ExchangeProvider, ProvidersSharingADirectoryNeverShareANumber) {
  const auto dir = FreshDir("exchange");
  auto planner = ExchangeProvider::Open(dir, Fast());
  auto judge = ExchangeProvider::Open(dir, Fast());
  ASSERT_TRUE(planner.has_value() && judge.has_value());
  constexpr int kCalls = 6;
  std::thread agent([&] {
    for (int n = 1; n <= 2 * kCalls; ++n) {
      const std::string stem = ExchangeProvider::Stem(n);
      ASSERT_TRUE(WaitFor(dir / (stem + ".request.json"))) << stem;
      auto request = ReadJsonFile(dir / (stem + ".request.json"));
      ASSERT_TRUE(request.has_value());
      const std::string last = (*request)["messages"].back()["content"];
      std::ofstream(dir / (stem + ".response.md.tmp")) << "answer to " << last;
      std::filesystem::rename(dir / (stem + ".response.md.tmp"), dir / (stem + ".response.md"));
    }
  });
  auto ask = [](ExchangeProvider& p, const std::string& who, std::vector<std::string>& out) {
    for (int i = 0; i < kCalls; ++i) {
      auto r = p.Chat({Message::User(fmt::format("{} {}", who, i))}, {});
      out.push_back(r ? r->text : r.error().ToString());
    }
  };
  std::vector<std::string> a, b;
  std::thread first([&] { ask(**planner, "planner", a); });
  std::thread second([&] { ask(**judge, "judge", b); });
  first.join();
  second.join();
  agent.join();
  for (int i = 0; i < kCalls; ++i) {
    EXPECT_EQ(a[std::size_t(i)], fmt::format("answer to planner {}", i));
    EXPECT_EQ(b[std::size_t(i)], fmt::format("answer to judge {}", i));
  }
  EXPECT_FALSE(
      std::filesystem::exists(dir / (ExchangeProvider::Stem(2 * kCalls + 1) + ".prompt.md")));
}

TEST(CommandProvider, PipesTheRequestJsonAndReadsStdout) {
  // The command echoes the last message's content back, computed from the JSON on stdin.
  CommandProvider provider(
      "python3 -c 'import json,sys; r=json.load(sys.stdin); "
      "sys.stdout.write(r[\"model\"]+\"|\"+r[\"role\"]+\"|\"+r[\"messages\"][-1][\"content\"])'");
  ChatOptions options;
  options.role = "codegen";
  auto r = provider.Chat({Message::User("line1\nline2 \"quoted\"")}, options);
  ASSERT_TRUE(r.has_value()) << r.error().ToString();
  EXPECT_EQ(r->text, "command|codegen|line1\nline2 \"quoted\"");
}

TEST(CommandProvider, FailureShowsStderrAndTimeoutKills) {
  CommandProvider failing("cat >/dev/null; echo 'no model loaded' >&2; exit 3");
  auto r = failing.Chat({Message::User("x")}, {});
  ASSERT_FALSE(r.has_value());
  EXPECT_THAT(r.error().message, HasSubstr("exit status 3"));
  EXPECT_THAT(r.error().message, HasSubstr("no model loaded"));

  CommandOptions options;
  options.timeout = std::chrono::milliseconds(100);
  CommandProvider slow("sleep 5", options);
  auto t = slow.Chat({Message::User(std::string(1 << 20, 'x'))}, {});  // stdin never read
  ASSERT_FALSE(t.has_value());
  EXPECT_EQ(t.error().code, ErrorCode::kTimeout);
}

TEST(CommandProvider, ACommandThatIgnoresStdinStillAnswers) {
  CommandProvider provider("printf 'fixed answer'");
  auto r = provider.Chat({Message::User(std::string(1 << 20, 'y'))}, {});
  ASSERT_TRUE(r.has_value()) << r.error().ToString();
  EXPECT_EQ(r->text, "fixed answer");
}

}  // namespace
}  // namespace ifl::llm
