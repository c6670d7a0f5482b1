// The HTML episode report from a record: one section per round with the graph as SVG (the
// round's added and changed nodes outlined), the program diff, CCSP bars and ranges, the goal
// check, pictures, calls; the verdict; escaping; and refusal of what is not a record.
#include "report/episode_html.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

#include "report/graph_svg.h"
#include "report/svg_charts.h"
#include "report_fixture.h"

namespace ifl::report {
namespace {

using testing_fixture::kDot0;
using testing_fixture::Record;

using ::testing::HasSubstr;
using ::testing::Not;

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(EpisodeHtmlTest, OneSectionPerRoundWithGraphDiffChartsAndVerdict) {
  EpisodeImages images;
  images.scene.push_back({"Before round 0, front view", "iVBORw0KGgo="});
  images.after[1].push_back({"After executing round 1, top view", "iVBORw0KGgp="});
  auto html = EpisodeHtml(Record(), images);
  ASSERT_TRUE(html) << html.error().ToString();
  const std::string& page = *html;
  EXPECT_EQ(Count(page, "<section class=\"round\""), 2u);
  EXPECT_THAT(page, HasSubstr("id=\"round-0\""));
  EXPECT_THAT(page, HasSubstr("id=\"round-1\""));
  // Both graphs laid out by Graphviz; in round 1 n5 is outlined green (added) and n2 orange.
  EXPECT_EQ(Count(page, "<div class=\"graph\">\n<svg"), 2u);
  const std::size_t round1 = page.find("id=\"round-1\"");
  const std::string second = page.substr(round1);
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(second, m, std::regex("<title>n5</title>\\s*<[^>]*stroke=\"#2ca02c\"")))
      << "n5 is not outlined green";
  EXPECT_TRUE(
      std::regex_search(second, m, std::regex("<title>n2</title>\\s*<[^>]*stroke=\"#ff7f0e\"")));
  EXPECT_FALSE(std::regex_search(page.substr(0, round1), std::regex("stroke=\"#2ca02c\"")))
      << "round 0 has no diff to mark";
  // The program diff, the charts and the goal check.
  EXPECT_THAT(second, HasSubstr("<span class=\"del\">- def gen_plan(initial, dz):</span>"));
  EXPECT_THAT(second, HasSubstr("<span class=\"add\">+ def gen_plan(initial):</span>"));
  EXPECT_THAT(second, HasSubstr("Subgoal blocks touched: 2"));
  EXPECT_THAT(page, HasSubstr("<svg class=\"bars\""));
  EXPECT_THAT(page, HasSubstr("Step 1, Action place, Violation: Unstable placement</text>"));
  EXPECT_THAT(page, HasSubstr("<svg class=\"ranges\""));
  EXPECT_THAT(page, HasSubstr("The block lands off the edge of the one below."));
  EXPECT_THAT(second, HasSubstr("object_0 sits on object_1"));
  EXPECT_THAT(second, HasSubstr("data:image/png;base64,iVBORw0KGgp="));
  EXPECT_THAT(page.substr(0, round1), HasSubstr("data:image/png;base64,iVBORw0KGgo="));
  EXPECT_THAT(page, HasSubstr("id=\"verdict\" class=\"verdict success\""));
  EXPECT_THAT(page, HasSubstr("Goal met after 1 feedback round<"));
  // Untrusted text is escaped; nothing is fetched or run.
  EXPECT_THAT(page, HasSubstr("Stack the red block on the &lt;blue&gt; one &amp; stop"));
  EXPECT_THAT(page, HasSubstr("Plan &lt;this&gt;"));
  EXPECT_THAT(page, Not(HasSubstr("<script")));
  EXPECT_THAT(page, Not(HasSubstr("src=\"http")));
  EXPECT_THAT(page, Not(HasSubstr("href=\"http")));
}

TEST(EpisodeHtmlTest, AFailedEpisodeSaysSoAndMissingPartsAreLeftOut) {
  Json record = Record();
  record["result"] = {{"success", false},
                      {"status", "failure"},
                      {"feedback_rounds", 5},
                      {"reason", "feedback budget used up"}};
  record["rounds"][1].erase("graph");
  record["rounds"][1]["check"].erase("ccsp");
  record.erase("exchanges");
  EpisodeImages images;
  images.note = "No pictures: this is not a tabletop scene.";
  auto html = EpisodeHtml(record, images);
  ASSERT_TRUE(html) << html.error().ToString();
  EXPECT_THAT(*html, HasSubstr("class=\"verdict failure\""));
  EXPECT_THAT(*html, HasSubstr("Not solved (failure) after 5 feedback rounds"));
  EXPECT_THAT(*html, HasSubstr("no planner, so there is no instruction graph"));
  EXPECT_THAT(*html, HasSubstr("No pictures: this is not a tabletop scene."));
  EXPECT_THAT(*html, HasSubstr("No model calls this round."));
}

TEST(EpisodeHtmlTest, WhatIsNotARecordIsRefused) {
  EXPECT_FALSE(EpisodeHtml(Json::object(), {}));
  EXPECT_FALSE(EpisodeHtml(Json{{"schema", "instructflow.episode/1"}}, {}));
  EXPECT_FALSE(EpisodeHtml(Json::array(), {}));
}

TEST(GraphSvgTest, LaysOutDotAndRefusesBrokenText) {
  auto svg = DotToSvg(MarkNodes(kDot0, {"n2"}, {}));
  ASSERT_TRUE(svg) << svg.error().ToString();
  EXPECT_TRUE(svg->starts_with("<svg"));
  EXPECT_THAT(*svg, HasSubstr("<title>n1</title>"));
  EXPECT_THAT(*svg, HasSubstr("Place it on the blue block"));
  EXPECT_THAT(MarkNodes(kDot0, {"n2"}, {"n1"}),
              HasSubstr("\"n2\" [color=\"#2ca02c\", penwidth=3];\n  \"n1\" [color=\"#ff7f0e\", "
                        "penwidth=3];\n}"));
  EXPECT_FALSE(DotToSvg("digraph { a -> ; }"));
  // Graphviz still works after a refused text.
  EXPECT_TRUE(DotToSvg("digraph { a -> b; }"));
}

// Layouts one after another in one process (as the report of every round of an episode) give
// the same SVG for the same graph: one Graphviz context serves them all (with a fresh context
// per layout, the second read font data the first one's had freed: ASan, heap-use-after-free).
TEST(GraphSvgTest, LayoutsOneAfterAnotherAgree) {
  auto first = DotToSvg(kDot0);
  auto marked = DotToSvg(MarkNodes(kDot0, {"n2"}, {"n1"}));
  auto again = DotToSvg(kDot0);
  ASSERT_TRUE(first && marked && again);
  EXPECT_EQ(*first, *again);
  EXPECT_NE(*first, *marked);
  EXPECT_THAT(*again, HasSubstr("Place it on the blue block"));
}

TEST(SvgChartsTest, BarsScaleToTheLargestAndRangesSpanBothSides) {
  const std::string bars = BarChart({{"a", 10}, {"b", 5}});
  std::smatch m;
  ASSERT_TRUE(std::regex_search(bars, m, std::regex("width=\"([0-9.]+)\" height=\"16\"")));
  const double first = std::stod(m[1]);
  const std::string rest = m.suffix();
  ASSERT_TRUE(std::regex_search(rest, m, std::regex("width=\"([0-9.]+)\" height=\"16\"")));
  EXPECT_NEAR(std::stod(m[1]), first / 2, 0.1);
  EXPECT_EQ(BarChart({}), "");
  const std::string ranges =
      RangeChart({{"dz", Spread{0, 1, 2, 3, 4, 10}, Spread{2, 3, 4, 5, 8, 5}}});
  EXPECT_THAT(ranges, HasSubstr(">dz</text>"));
  EXPECT_THAT(ranges, HasSubstr("failing samples: 10 (min 0, median 2, max 4)"));
  EXPECT_THAT(ranges, HasSubstr("passing samples: 5 (min 2, median 4, max 8)"));
  EXPECT_THAT(ranges, HasSubstr(">8</text>")) << "the axis ends at the largest sample";
}

}  // namespace
}  // namespace ifl::report
