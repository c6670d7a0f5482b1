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
  auto s = SummaryFromRecord(
      Json{{"task", "star"}, {"method", "cap"}, {"seed", 1}, {"success", false}});
  ASSERT_TRUE(s) << s.error().ToString();
  EXPECT_EQ(s->feedback_rounds, 0);
  EXPECT_FALSE(s->wall_seconds.has_value());
  EXPECT_FALSE(s->OtherSeconds().has_value());
  EXPECT_FALSE(s->TotalTokens().has_value());
  // A partial metrics object: only what is there.
  auto p = SummaryFromRecord(Json{{"task", "star"},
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

}  // namespace
}  // namespace ifl::eval
