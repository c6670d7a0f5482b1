// Resuming an interrupted episode: the answers of the kept transcript are served once each, in
// order, then the live provider takes over for good; the live answers are appended to the same
// transcript; a half-written last line (a SIGKILL during the write) is cut before appending.
#include "llm/resume_provider.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "llm/record_provider.h"
#include "llm/transcript.h"
#include "test_util.h"

namespace ifl::llm {
namespace {

using testing::CountingProvider;
using testing::FreshDir;

std::vector<Message> Ask(const std::string& text) { return {Message::User(text)}; }

TEST(ResumeProvider, ServesThePaidAnswersThenGoesLiveAndKeepsRecording) {
  const auto dir = FreshDir("resume");
  const auto file = dir / "episode.transcript.jsonl";
  auto first_live = std::make_shared<CountingProvider>("paid");
  {
    RecordProvider interrupted(first_live, file);
    ASSERT_TRUE(interrupted.Chat(Ask("plan"), {}));
    ASSERT_TRUE(interrupted.Chat(Ask("code"), {}));
  }
  // a SIGKILL while the third answer was being written
  std::ofstream(file, std::ios::app) << "{\"request\": {\"model\": \"pa";
  auto cut = TrimPartialLastLine(file);
  ASSERT_TRUE(cut) << cut.error().ToString();
  EXPECT_GT(*cut, 0u);
  auto replay = ReplayProvider::Open(file);
  ASSERT_TRUE(replay) << replay.error().ToString();

  auto live = std::make_shared<CountingProvider>("live");
  ResumeProvider resumed(std::move(*replay), std::make_shared<RecordProvider>(live, file));
  auto plan = resumed.Chat(Ask("plan"), {});
  auto code = resumed.Chat(Ask("code"), {});
  ASSERT_TRUE(plan && code);
  EXPECT_EQ(plan->text, "paid says: plan#1");  // the answers already paid for
  EXPECT_EQ(code->text, "paid says: code#2");
  EXPECT_EQ(live->calls(), 0);
  EXPECT_FALSE(resumed.live());
  auto constraints = resumed.Chat(Ask("constraints"), {});
  ASSERT_TRUE(constraints);
  EXPECT_EQ(constraints->text, "live says: constraints#1");
  // once live, a request the transcript holds is not served from it again
  auto again = resumed.Chat(Ask("plan"), {});
  EXPECT_EQ(again->text, "live says: plan#2");
  EXPECT_TRUE(resumed.live());
  EXPECT_EQ(resumed.replayed(), 2);
  // the transcript now holds all four answers, every line whole
  auto entries = ReadTranscript(file);
  ASSERT_TRUE(entries) << entries.error().ToString();
  ASSERT_EQ(entries->size(), 4u);
  EXPECT_EQ((*entries)[2].response.text, "live says: constraints#1");
}

TEST(ResumeProvider, EachRecordedAnswerIsUsedOnce) {
  const auto dir = FreshDir("resume");
  const auto file = dir / "t.jsonl";
  {
    RecordProvider recorder(std::make_shared<CountingProvider>("paid"), file);
    ASSERT_TRUE(recorder.Chat(Ask("same"), {}));
  }
  EXPECT_EQ(*TrimPartialLastLine(file), 0u);
  auto live = std::make_shared<CountingProvider>("live");
  ResumeProvider resumed(std::move(*ReplayProvider::Open(file)), live);
  EXPECT_EQ(resumed.Chat(Ask("same"), {})->text, "paid says: same#1");
  // replay alone would repeat its last answer; a resumed episode asks the model
  EXPECT_EQ(resumed.Chat(Ask("same"), {})->text, "live says: same#1");
}

}  // namespace
}  // namespace ifl::llm
