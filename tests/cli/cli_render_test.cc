// End-to-end tests of `instructflow render`: the scene, a plan one frame per action, an
// episode record's final state, same pixels for the same input, and clear errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.h"
#include "core/json.h"
#include "render/image.h"

namespace ifl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing_support::ExpectOneLineError;
using testing_support::RunResult;
using testing_support::Slurp;

fs::path Scratch() { return testing_support::ScratchDir("cli_render"); }
RunResult CliRenderRunCli(const std::string& args) {
  return testing_support::RunCli(args, Scratch());
}

render::Image ReadPng(const fs::path& path) {
  auto image = render::DecodePng(Slurp(path), path.string());
  EXPECT_TRUE(image) << image.error().ToString();
  return image ? *image : render::Image{};
}

TEST(CliRenderTest, DrawsTheSceneAndOneFramePerPlanAction) {
  const fs::path out = Scratch() / "plan";
  fs::remove_all(out);
  const RunResult r = CliRenderRunCli(
      "render --task pyramid --seed 1 --plan tests/data/plans/pyramid_seed1.json "
      "--width 160 --height 120 --out " +
      out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* view : {"front", "top"}) {
    EXPECT_TRUE(fs::exists(out / fmt::format("scene-{}.png", view))) << view;
  }
  auto plan = ReadJsonFile("tests/data/plans/pyramid_seed1.json");
  ASSERT_TRUE(plan);
  const Json& actions = plan->is_array() ? *plan : (*plan)["plan"];
  ASSERT_FALSE(actions.empty());
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const std::string name = actions[i]["name"].get<std::string>();
    const fs::path frame = out / fmt::format("plan-{:02}-{}-front.png", i + 1, name);
    ASSERT_TRUE(fs::exists(frame)) << frame;
    const render::Image image = ReadPng(frame);
    EXPECT_EQ(image.width, 160);
    EXPECT_EQ(image.height, 120);
  }
  EXPECT_THAT(r.out,
              HasSubstr(fmt::format("Rendered {} images (160x120)", 2 * (actions.size() + 1))));
  // The plan moves blocks: the last frame is not the scene.
  EXPECT_NE(Slurp(out / "scene-top.png"),
            Slurp(out / fmt::format("plan-{:02}-{}-top.png", actions.size(),
                                    actions.back()["name"].get<std::string>())));
}

TEST(CliRenderTest, DrawsADrawingTasksCanvasAsSvgAndPng) {
  const fs::path out = Scratch() / "canvas";
  fs::remove_all(out);
  const RunResult r = CliRenderRunCli(
      "render --task star --seed 1 --plan tests/data/plans/star_seed1.json --width 240 --out " +
      out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* stem : {"canvas-scene", "canvas-plan"}) {
    EXPECT_THAT(Slurp(out / (std::string(stem) + ".svg")), HasSubstr("<svg")) << stem;
    const render::Image image = ReadPng(out / (std::string(stem) + ".png"));
    EXPECT_EQ(image.width, 240);
    EXPECT_EQ(image.height, 240);
  }
  EXPECT_THAT(r.out, HasSubstr("Drew 4 files (240x240 canvas)"));
  // The plan draws strokes: its canvas is not the empty scene's.
  EXPECT_NE(Slurp(out / "canvas-scene.png"), Slurp(out / "canvas-plan.png"));
}

TEST(CliRenderTest, TheSameInputGivesTheSameFiles) {
  const fs::path a = Scratch() / "same_a", b = Scratch() / "same_b";
  for (const fs::path& dir : {a, b}) {
    const RunResult r = CliRenderRunCli(
        "render --task unstack --seed 2 --view top --width 200 --height 150 --out " + dir.string());
    ASSERT_EQ(r.code, 0) << r.err;
  }
  EXPECT_EQ(Slurp(a / "scene-top.png"), Slurp(b / "scene-top.png"));
  EXPECT_FALSE(fs::exists(a / "scene-front.png"));
}

TEST(CliRenderTest, DrawsTheFinalStateOfARecordFromItsScene) {
  // A record as `run` writes it, reduced to what render reads: the scene and a round whose
  // execution moved object_0 (a block) 10 cm along x.
  const RunResult scene = CliRenderRunCli("scene --task unstack --seed 0 --json");
  ASSERT_EQ(scene.code, 0) << scene.err;
  Json record;
  record["scene"] = Json::parse(scene.out);
  Json state;
  state["held"] = nullptr;
  for (const Json& o : record["scene"]["objects"]) {
    Json pose = o["pose"];
    if (o["name"] == "object_6") pose[0] = pose[0].get<double>() + 0.1;
    state["objects"].push_back({{"name", o["name"]}, {"pose", pose}});
  }
  record["rounds"] =
      Json::array({{{"round", 0}, {"check", {{"execution", {{"final_state", state}}}}}},
                   {{"round", 1}, {"check", {{"execution", nullptr}}}}});
  const fs::path file = Scratch() / "record.json";
  std::ofstream(file) << record.dump();
  const fs::path out = Scratch() / "final";
  const RunResult r = CliRenderRunCli("render --state " + file.string() +
                                      " --width 160 --height 120 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "final-top.png"));
  EXPECT_NE(Slurp(out / "final-top.png"), Slurp(out / "scene-top.png"));

  // A record without an executed round says so.
  record["rounds"] = Json::array({{{"round", 0}, {"check", {{"execution", nullptr}}}}});
  std::ofstream(file) << record.dump();
  ExpectOneLineError(CliRenderRunCli("render --state " + file.string() + " --out " + out.string()),
                     "no executed final state");
}

TEST(CliRenderTest, BadInputIsAOneLineError) {
  const std::string out = " --out " + (Scratch() / "bad").string();
  ExpectOneLineError(CliRenderRunCli("render --task star --seed 1 --width 4" + out),
                     "canvas picture size 4");
  ExpectOneLineError(CliRenderRunCli("render --task pyramid --seed 1 --view side" + out),
                     "unknown view 'side'");
  ExpectOneLineError(CliRenderRunCli("render" + out), "give --task NAME");
  ExpectOneLineError(CliRenderRunCli("render --task pyramid --seed 1 --width 3" + out),
                     "width and height");
  const fs::path scene = Scratch() / "scene.json";
  std::ofstream(scene) << CliRenderRunCli("scene --task pyramid --seed 1 --json").out;
  ExpectOneLineError(CliRenderRunCli("render --scene " + scene.string() +
                                     " --plan tests/data/plans/pyramid_seed1.json" + out),
                     "--plan needs --task");
}

TEST(CliReportEpisodeTest, WritesThePageBesideTheRecordAndRefusesOtherFiles) {
  // A record reduced to what every record has: the schema, the scene and one round.
  const RunResult scene = CliRenderRunCli("scene --task unstack --seed 0 --json");
  ASSERT_EQ(scene.code, 0) << scene.err;
  const Json record = {
      {"schema", "instructflow.episode/1"},
      {"method", "instructflow"},
      {"task", "unstack"},
      {"domain", "blocks"},
      {"seed", 0},
      {"scene", Json::parse(scene.out)},
      {"rounds", Json::array({{{"round", 0}, {"check", {{"outcome", "infeasible"}}}}})},
      {"result", {{"success", false}, {"status", "failure"}}}};
  const fs::path file = Scratch() / "episode.json";
  std::ofstream(file) << record.dump();
  const RunResult r = CliRenderRunCli("report episode " + file.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path html = Scratch() / "episode.html";
  EXPECT_THAT(r.out, HasSubstr("Episode report: " + html.string()));
  const std::string page = Slurp(html);
  EXPECT_THAT(page, HasSubstr("<section class=\"round\" id=\"round-0\""));
  EXPECT_THAT(page, HasSubstr("src=\"data:image/png;base64,")) << "the scene is pictured";
  EXPECT_THAT(page, HasSubstr("class=\"verdict failure\""));

  const fs::path other = Scratch() / "other.json";
  std::ofstream(other) << "{\"objects\": []}";
  ExpectOneLineError(CliRenderRunCli("report episode " + other.string() + " -o " +
                                     (Scratch() / "x.html").string()),
                     "not an episode record");
  EXPECT_FALSE(fs::exists(Scratch() / "x.html"));
}

TEST(CliReportHtmlTest, AnIndexWithThePaperTablesLinksOnePagePerStoredEpisode) {
  const fs::path runs = Scratch() / "html_runs";
  fs::remove_all(runs);
  const RunResult demo = CliRenderRunCli("demo --task unstack --seed 0 --out " + runs.string());
  ASSERT_EQ(demo.code, 0) << demo.err;
  const fs::path store = Scratch() / "html.sqlite";
  fs::remove(store);
  const fs::path record = runs / "instructflow-unstack-seed0.json";
  ASSERT_TRUE(fs::exists(record));
  EXPECT_TRUE(fs::exists(runs / "instructflow-unstack-seed0.html")) << "demo writes the report";
  const RunResult imported =
      CliRenderRunCli("bench import " + store.string() + " " + record.string());
  ASSERT_EQ(imported.code, 0) << imported.err;
  const fs::path out = Scratch() / "html_site";
  const RunResult r = CliRenderRunCli("report html --no-pictures --store " + store.string() +
                                      " -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Wrote 1 episode page and " + (out / "index.html").string()));
  const std::string index = Slurp(out / "index.html");
  EXPECT_THAT(index, HasSubstr("<h2>Table 1"));
  EXPECT_THAT(index, HasSubstr("<a href=\"episodes/instructflow-unstack-seed0.html\">"));
  const std::string page = Slurp(out / "episodes" / "instructflow-unstack-seed0.html");
  EXPECT_THAT(page, HasSubstr("<section class=\"round\" id=\"round-0\""));
  EXPECT_THAT(page, HasSubstr("No pictures (written with --no-pictures)."));
  ExpectOneLineError(
      CliRenderRunCli("report html --store " + record.string() + " -o " + out.string()),
      record.string());
}

}  // namespace
}  // namespace ifl
