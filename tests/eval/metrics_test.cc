#include "eval/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ifl::eval {
namespace {

EpisodeSummary Episode(std::string task, std::string method, int seed, bool success, int rounds,
                       std::optional<double> wall, std::optional<double> model = std::nullopt) {
  EpisodeSummary s;
  s.key = {std::move(task), std::move(method), seed};
  s.success = success;
  s.feedback_rounds = rounds;
  s.wall_seconds = wall;
  s.model_seconds = model;
  return s;
}

TEST(Metrics, MeanAndPopulationStd) {
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};
  const MeanStd m = ComputeMeanStd(v);
  EXPECT_EQ(m.n, 8);
  EXPECT_DOUBLE_EQ(m.mean, 5.0);
  EXPECT_DOUBLE_EQ(m.std, 2.0);
  // The paper's Table 6 cell 0.50 ± 1.50: one 5 among ten episodes.
  const std::vector<double> paper = {5, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const MeanStd p = ComputeMeanStd(paper);
  EXPECT_DOUBLE_EQ(p.mean, 0.5);
  EXPECT_DOUBLE_EQ(p.std, 1.5);
  EXPECT_EQ(ComputeMeanStd(std::vector<double>{}).n, 0);
  EXPECT_DOUBLE_EQ(ComputeMeanStd(std::vector<double>{3.0}).std, 0.0);
}

TEST(Metrics, AggregatesPerTaskAndMethod) {
  std::vector<EpisodeSummary> eps = {
      Episode("pyramid", "proc3s", 1, false, 5, 150.0, 100.0),
      Episode("pyramid", "proc3s", 2, true, 1, 50.0, 30.0),
      Episode("pyramid", "proc3s", 3, true, 0, std::nullopt),  // no timing reported
      Episode("star", "proc3s", 1, true, 0, 20.0, 5.0),
      Episode("pyramid", "instructflow", 1, true, 2, 40.0, 10.0),
  };
  eps[0].model_calls = 6;
  eps[1].model_calls = 2;
  eps[0].prompt_tokens = 1000;
  eps[0].completion_tokens = 200;
  eps[1].completion_tokens = 50;
  eps[0].ccsp_samples = 250;
  const auto cells = Aggregate(eps);
  ASSERT_EQ(cells.size(), 3u);
  const CellMetrics& c = cells.at({"pyramid", "proc3s"});
  EXPECT_EQ(c.episodes, 3);
  EXPECT_EQ(c.successes, 2);
  EXPECT_DOUBLE_EQ(c.SuccessRate(), 2.0 / 3.0);
  EXPECT_EQ(c.feedback_rounds.n, 3);
  EXPECT_DOUBLE_EQ(c.feedback_rounds.mean, 2.0);
  EXPECT_EQ(c.wall_seconds.n, 2);  // the episode without timing is left out of the mean
  EXPECT_DOUBLE_EQ(c.wall_seconds.mean, 100.0);
  EXPECT_DOUBLE_EQ(c.wall_seconds.std, 50.0);
  EXPECT_DOUBLE_EQ(c.model_seconds.mean, 65.0);
  EXPECT_DOUBLE_EQ(c.other_seconds.mean, 35.0);  // (50 + 20) / 2
  EXPECT_DOUBLE_EQ(c.other_seconds.std, 15.0);
  EXPECT_EQ(c.total_model_calls, 8);
  EXPECT_DOUBLE_EQ(c.model_calls.mean, 4.0);
  EXPECT_EQ(c.total_tokens, 1250);
  EXPECT_EQ(c.tokens.n, 2);
  EXPECT_EQ(c.total_ccsp_samples, 250);
  EXPECT_EQ(c.ccsp_samples.n, 1);

  const CellMetrics all = AggregateMethod(eps, "proc3s");
  EXPECT_EQ(all.episodes, 4);
  EXPECT_EQ(all.successes, 3);
  EXPECT_EQ(all.task, "*");
}

}  // namespace
}  // namespace ifl::eval
