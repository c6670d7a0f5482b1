#include "eval/progress_bar.h"

#include <gtest/gtest.h>

namespace ifl::eval {
namespace {

TEST(ProgressBar, RendersCountsAndEta) {
  ProgressCounts c;
  c.total = 40;
  c.done = 9;
  c.success = 6;
  c.errors = 1;
  c.per_method = {{"instructflow", {4, 5}}, {"proc3s", {2, 4}}};
  EXPECT_EQ(RenderProgress(c, 100.0, 8),
            "[##------] 10/40  success 6/9 (67%)  instructflow 4/5  proc3s 2/4  errors 1  "
            "elapsed 1m40s  ETA 5m00s");
  ProgressCounts none;
  none.total = 3;
  EXPECT_EQ(RenderProgress(none, 0.0, 4), "[----] 0/3  success 0/0  errors 0  elapsed 0s  ETA --");
  ProgressCounts all;
  all.total = 2;
  all.done = 2;
  all.success = 2;
  EXPECT_EQ(RenderProgress(all, 4000.0, 4),
            "[####] 2/2  success 2/2 (100%)  errors 0  elapsed 1h06m  done");
}

TEST(ProgressBar, CountsFinishedEpisodes) {
  ProgressBar bar(nullptr, 3);
  bar.Finished("cap", true);
  bar.Finished("cap", false);
  bar.Failed();
  const ProgressCounts c = bar.counts();
  EXPECT_EQ(c.done, 2);
  EXPECT_EQ(c.success, 1);
  EXPECT_EQ(c.errors, 1);
  EXPECT_EQ(c.per_method.at("cap"), std::make_pair(1, 2));
}

}  // namespace
}  // namespace ifl::eval
