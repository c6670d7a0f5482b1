#include "eval/episode_summary.h"

#include <gtest/gtest.h>

namespace ifl::eval {
namespace {

TEST(EpisodeSummary, ReadsEveryMetric) {
  const Json record = {{"task", "pyramid"},
                       {"method", "instructflow"},
                       {"seed", 3},
                       {"success", true},
                       {"metrics",
                        {{"feedback_rounds", 2},
                         {"wall_seconds", 12.5},
                         {"model_seconds", 9.0},
                         {"model_calls", 5},
                         {"prompt_tokens", 4000},
                         {"completion_tokens", 700},
                         {"ccsp_samples", 321},
                         {"ccsp_seconds", 1.5}}}};
  auto s = SummaryFromRecord(record);
  ASSERT_TRUE(s) << s.error().ToString();
  EXPECT_EQ(s->key, (EpisodeKey{"pyramid", "instructflow", 3}));
  EXPECT_TRUE(s->success);
  EXPECT_EQ(s->feedback_rounds, 2);
  EXPECT_DOUBLE_EQ(*s->wall_seconds, 12.5);
  EXPECT_DOUBLE_EQ(*s->OtherSeconds(), 3.5);
  EXPECT_EQ(*s->model_calls, 5);
  EXPECT_EQ(*s->TotalTokens(), 4700);
  EXPECT_EQ(*s->ccsp_samples, 321);
  EXPECT_DOUBLE_EQ(*s->ccsp_seconds, 1.5);
}

TEST(EpisodeSummary, MissingOptionalMetricsAreNotReported) {
  auto s =
      SummaryFromRecord(Json{{"task", "star"}, {"method", "cap"}, {"seed", 1}, {"success", false}});
  ASSERT_TRUE(s) << s.error().ToString();
  EXPECT_EQ(s->feedback_rounds, 0);
  EXPECT_FALSE(s->wall_seconds.has_value());
  EXPECT_FALSE(s->OtherSeconds().has_value());
  EXPECT_FALSE(s->TotalTokens().has_value());
  // A partial metrics object: only what is there.
  auto p =
      SummaryFromRecord(Json{{"task", "star"},
                             {"method", "cap"},
                             {"seed", 1},
                             {"success", false},
                             {"metrics", {{"wall_seconds", 3.0}, {"prompt_tokens", nullptr}}}});
  ASSERT_TRUE(p);
  EXPECT_DOUBLE_EQ(*p->wall_seconds, 3.0);
  EXPECT_FALSE(p->model_seconds.has_value());
  EXPECT_FALSE(p->OtherSeconds().has_value());
  EXPECT_FALSE(p->prompt_tokens.has_value());
}

TEST(EpisodeSummary, BadFieldsGiveLocatedErrors) {
  Json base = {{"task", "star"}, {"method", "cap"}, {"seed", 1}, {"success", true}};
  Json no_success = base;
  no_success.erase("success");
  auto e1 = SummaryFromRecord(no_success, "ep.json");
  ASSERT_FALSE(e1);
  EXPECT_EQ(e1.error().where, "ep.json: /success");

  Json wrong = base;
  wrong["success"] = "yes";
  EXPECT_FALSE(SummaryFromRecord(wrong));

  Json negative = base;
  negative["metrics"] = {{"wall_seconds", -1.0}};
  auto e3 = SummaryFromRecord(negative, "ep.json");
  ASSERT_FALSE(e3);
  EXPECT_EQ(e3.error().where, "ep.json: /metrics/wall_seconds");

  Json fractional = base;
  fractional["metrics"] = {{"model_calls", 2.5}};
  auto e4 = SummaryFromRecord(fractional, "ep.json");
  ASSERT_FALSE(e4);
  EXPECT_EQ(e4.error().where, "ep.json: /metrics/model_calls");

  EXPECT_FALSE(SummaryFromRecord(Json::array()));
  Json empty_task = base;
  empty_task["task"] = "";
  EXPECT_FALSE(SummaryFromRecord(empty_task));
}

// The methods' record (docs/episode-record.md on branch agents-loop), trimmed to the fields
// the summary reads plus some it ignores.
TEST(EpisodeSummary, ReadsTheMethodsEpisodeSchema) {
  auto record = ParseJson(R"({
    "schema": "instructflow.episode/1", "method": "instructflow", "task": "unstack",
    "domain": "blocks", "seed": 3, "goal": "Put the green block in the green bowl",
    "result": {"success": true, "status": "success", "feedback_rounds": 2, "reason": "ok"},
    "timings": {"total_seconds": 41.5},
    "tokens": {"total": {"calls": 7, "cached": 1, "prompt_tokens": 9000,
                         "completion_tokens": 1500, "latency_ms": 30250.0}},
    "rounds": [
      {"round": 0, "check": {"outcome": "infeasible",
                             "ccsp": {"samples_used": 250, "timing": {"total_seconds": 2.5}}}},
      {"round": 1, "check": {"outcome": "program_error", "ccsp": null}},
      {"round": 2, "check": {"outcome": "success",
                             "ccsp": {"samples_used": 17, "timing": {"total_seconds": 0.25}}}}
    ]})",
                          "record");
  ASSERT_TRUE(record);
  auto s = SummaryFromRecord(*record);
  ASSERT_TRUE(s) << s.error().ToString();
  EXPECT_EQ(s->key, (EpisodeKey{"unstack", "instructflow", 3}));
  EXPECT_TRUE(s->success);
  EXPECT_EQ(s->feedback_rounds, 2);
  EXPECT_DOUBLE_EQ(*s->wall_seconds, 41.5);
  EXPECT_DOUBLE_EQ(*s->model_seconds, 30.25);
  EXPECT_DOUBLE_EQ(*s->OtherSeconds(), 11.25);
  EXPECT_EQ(*s->model_calls, 7);
  EXPECT_EQ(*s->TotalTokens(), 10500);
  EXPECT_EQ(*s->ccsp_samples, 267);
  EXPECT_DOUBLE_EQ(*s->ccsp_seconds, 2.75);

  Json bad = *record;
  bad["rounds"][2]["check"]["ccsp"]["samples_used"] = "many";
  auto e = SummaryFromRecord(bad, "ep.json");
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().where, "ep.json: /rounds/2/check/ccsp/samples_used");
  Json no_result = *record;
  no_result.erase("result");
  auto e2 = SummaryFromRecord(no_result, "ep.json");
  ASSERT_FALSE(e2);
  EXPECT_EQ(e2.error().where, "ep.json: /result/success");
}

}  // namespace
}  // namespace ifl::eval

namespace ifl::eval {
namespace {

TEST(EpisodeSummary, NoiseConditionIsPartOfTheKey) {
  Json record = {{"task", "line"}, {"method", "instructflow"}, {"seed", 4}, {"success", true}};
  auto clean = SummaryFromRecord(record, "ep.json");
  ASSERT_TRUE(clean);
  EXPECT_TRUE(clean->key.noise.IsClean());
  record["noise"] = {{"pose_sigma", 0.005}};
  auto pose = SummaryFromRecord(record, "ep.json");
  ASSERT_TRUE(pose) << pose.error().ToString();
  EXPECT_EQ(pose->key, (EpisodeKey{"line", "instructflow", 4, {0.005, FeedbackNoise::kNone}}));
  // The methods' record layout reads it from the same place.
  Json full = {{"schema", "instructflow.episode/1"},
               {"task", "line"},
               {"method", "cap"},
               {"seed", 1},
               {"result", {{"success", false}}},
               {"noise", {{"pose_sigma", 0}, {"feedback", "incorrect"}}}};
  auto wrong = SummaryFromRecord(full, "ep.json");
  ASSERT_TRUE(wrong) << wrong.error().ToString();
  EXPECT_EQ(wrong->key.noise.feedback, FeedbackNoise::kIncorrect);
  full["noise"]["feedback"] = "noisy";
  auto bad = SummaryFromRecord(full, "ep.json");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().ToString().find("ep.json: /noise/feedback"), std::string::npos)
      << bad.error().ToString();
}

}  // namespace
}  // namespace ifl::eval
