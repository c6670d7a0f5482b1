// The HTML episode report in a real browser: headless Chromium (Debian `chromium`, installed
// by scripts/setup.sh) opens a page offline (every request would go to a dead proxy), its DOM
// has one section per round, the graph SVG and the verdict, and its screenshot is not blank.
// Skipped, with a message, where Chromium is not installed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "render/image.h"
#include "report/episode_html.h"
#include "report_fixture.h"

namespace ifl::report {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string FindChromium() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (fs::exists(p)) return p;
  }
  return {};
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t BrowserCount(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class BrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    chromium_ = FindChromium();
    if (chromium_.empty()) {
      GTEST_SKIP() << "Chromium is not installed (Debian package chromium, installed by "
                      "scripts/setup.sh): the report is not checked in a browser";
    }
    dir_ = fs::temp_directory_path() / ("ifl_browser_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    auto html = EpisodeHtml(testing_fixture::TwoRoundRecord(), testing_fixture::Pictures());
    ASSERT_TRUE(html) << html.error().ToString();
    page_ = dir_ / "report.html";
    std::ofstream(page_) << *html;
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  // Runs Chromium headless and offline on the page with `flags`; stdout goes to `out`.
  int Chromium(const std::string& flags, const fs::path& out) {
    const std::string command =
        chromium_ + " --headless --no-sandbox --disable-gpu --no-first-run " +
        "--proxy-server=127.0.0.1:9 --user-data-dir=" + (dir_ / "profile").string() + " " + flags +
        " file://" + page_.string() + " >" + out.string() + " 2>" + (dir_ / "stderr.txt").string();
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::string chromium_;
  fs::path dir_, page_;
};

TEST_F(BrowserTest, TheDomHasOneSectionPerRoundTheGraphAndTheVerdict) {
  ASSERT_EQ(Chromium("--dump-dom", dir_ / "dom.html"), 0) << Slurp(dir_ / "stderr.txt");
  const std::string dom = Slurp(dir_ / "dom.html");
  EXPECT_EQ(BrowserCount(dom, "<section class=\"round\""), 2u) << dom.substr(0, 400);
  EXPECT_THAT(dom, HasSubstr("<div class=\"graph\">"));
  EXPECT_THAT(dom, HasSubstr("<title>n5</title>")) << "the graph's SVG nodes are in the DOM";
  EXPECT_THAT(dom, HasSubstr("<section id=\"verdict\" class=\"verdict success\">"));
  EXPECT_THAT(dom, HasSubstr("Goal met after 1 feedback round"));
}

TEST_F(BrowserTest, TheScreenshotIsNotBlank) {
  const fs::path shot = dir_ / "shot.png";
  ASSERT_EQ(Chromium("--hide-scrollbars --window-size=1100,1500 --screenshot=" + shot.string(),
                     dir_ / "stdout.txt"),
            0)
      << Slurp(dir_ / "stderr.txt");
  auto image = render::DecodePng(Slurp(shot), shot.string());
  ASSERT_TRUE(image) << image.error().ToString();
  EXPECT_EQ(image->width, 1100);
  std::size_t inked = 0;
  std::set<int> colours;
  for (int y = 0; y < image->height; y += 2) {
    for (int x = 0; x < image->width; x += 2) {
      const render::Rgb p = image->At(x, y);
      if (p.r < 200 || p.g < 200 || p.b < 200) ++inked;
      colours.insert((p.r >> 4) << 8 | (p.g >> 4) << 4 | (p.b >> 4));
    }
  }
  const double share = double(inked) / double((image->width / 2) * (image->height / 2));
  EXPECT_GT(share, 0.02) << "the page is (nearly) blank";
  EXPECT_GT(colours.size(), 20u) << "text, badges, the graph and the picture give many colours";
  // The scene picture (the fixture's red square) is drawn.
  bool red = false;
  for (int y = 0; y < image->height && !red; ++y) {
    for (int x = 0; x < image->width && !red; ++x) {
      const render::Rgb p = image->At(x, y);
      red = p.r > 200 && p.g < 40 && p.b < 40;
    }
  }
  EXPECT_TRUE(red) << "the inline PNG is not shown";
}

}  // namespace
}  // namespace ifl::report
