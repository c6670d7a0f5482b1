// The host's reading of the worker's JSON reply lines (program/worker_reply.h). Model code can
// forge these lines, so mistyped fields must read as missing or as an error, never throw; the
// inputs below are the fuzz target worker_protocol's findings (docs/fuzzing.md).
#include "program/worker_reply.h"

#include <gtest/gtest.h>

#include <variant>

namespace ifl::program {
namespace {

Json WorkerReplyJson(std::string_view text) {
  auto j = ParseJson(text, "reply");
  EXPECT_TRUE(j.has_value());
  return j ? *j : Json();
}

TEST(WorkerReplyTest, ReadsAWellFormedLoadReply) {
  const Json r = WorkerReplyJson(
      R"({"id": 1, "ok": true, "stdout": "hi", "domain": [{"kind": "continuous", "min": -0.1,
          "max": 0.1, "name": "x"}, {"kind": "discrete", "values": [1, "a"], "name": "d"},
          {"kind": "grasp", "object": "object_1", "name": "g"}]})");
  EXPECT_TRUE(ReplyOk(r));
  EXPECT_EQ(ReplyText(r, "stdout"), "hi");
  auto d = DomainFromJson(r["domain"]);
  ASSERT_TRUE(d.has_value()) << d.error().FeedbackText();
  ASSERT_EQ(d->size(), 3u);
  EXPECT_EQ((*d)[0], (ParameterSpec{"x", ContinuousSampler{-0.1, 0.1}}));
  EXPECT_EQ(std::get<DiscreteSampler>((*d)[1].sampler).values.size(), 2u);
  EXPECT_EQ(std::get<GraspSampler>((*d)[2].sampler).object, "object_1");
}

// fuzz/worker_protocol crash-04d1a458: a number where the sampler kind belongs.
TEST(WorkerReplyTest, DomainEntryWithNumericKindIsAnError) {
  const Json r = WorkerReplyJson(
      R"({"id": 1, "ok": true, "stdout": "", "domain": [{"kind": 0.1, "name": "x"},
          {"kind": "dbject_1", "name": "g"}]})");
  auto d = DomainFromJson(r["domain"]);
  ASSERT_FALSE(d.has_value());
  EXPECT_EQ(d.error().kind, ProgramErrorKind::kInvalid);
  EXPECT_NE(d.error().message.find("unknown sampler kind ''"), std::string::npos)
      << d.error().message;
}

TEST(WorkerReplyTest, DomainEntriesThatAreNotObjectsAreAnError) {
  for (const char* domain : {R"([1])", R"(["x"])", R"([null])", R"([[{"kind": "grasp"}]])"}) {
    auto d = DomainFromJson(WorkerReplyJson(domain));
    ASSERT_FALSE(d.has_value()) << domain;
    EXPECT_EQ(d.error().kind, ProgramErrorKind::kInternal) << domain;
  }
  // A mistyped name reads as "" (and does not throw).
  auto unnamed = DomainFromJson(WorkerReplyJson(R"([{"kind": "grasp", "name": 7}])"));
  ASSERT_TRUE(unnamed.has_value());
  EXPECT_EQ((*unnamed)[0].name, "");
}

TEST(WorkerReplyTest, ErrorWithMistypedFieldsReadsThemAsMissing) {
  const ProgramError e = ErrorFromJson(
      WorkerReplyJson(R"({"kind": 3, "message": ["m"], "traceback": {"t": 1}, "line": "4"})"));
  EXPECT_EQ(e.kind, ProgramErrorKind::kInternal);
  EXPECT_EQ(e.message, "");
  EXPECT_EQ(e.traceback, "");
  EXPECT_EQ(e.line, 0);
  for (const char* line : {R"({"line": 1e300})", R"({"line": -3})", R"({"line": 4294967296})",
                           R"({"line": 18446744073709551615})"}) {
    EXPECT_EQ(ErrorFromJson(WorkerReplyJson(line)).line, 0) << line;
  }
  EXPECT_EQ(ErrorFromJson(WorkerReplyJson(R"({"kind": "timeout", "line": 12})")).line, 12);
  EXPECT_EQ(ErrorFromJson(WorkerReplyJson(R"({"kind": "timeout"})")).kind,
            ProgramErrorKind::kTimeout);
}

// tests/data/hostile/forge_mistyped_ok.py writes this line in place of the worker's answer.
TEST(WorkerReplyTest, OkThatIsNotABooleanIsNotOk) {
  const Json r = WorkerReplyJson(R"({"id": 2, "ok": "yes", "stdout": 5, "busy_ns": "x"})");
  EXPECT_FALSE(ReplyOk(r));
  EXPECT_EQ(ReplyText(r, "stdout"), "");
  EXPECT_FALSE(ReplyOk(WorkerReplyJson(R"({"ok": 1})")));
  EXPECT_FALSE(ReplyOk(WorkerReplyJson(R"([true])")));
  EXPECT_TRUE(ReplyOk(WorkerReplyJson(R"({"ok": true})")));
}

}  // namespace
}  // namespace ifl::program
