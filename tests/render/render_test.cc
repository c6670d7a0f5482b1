// Offscreen renders of the twin's scenes: colours where objects project, the table where
// nothing is, moved objects, and identical pixels for identical input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/canvas.h"
#include "render/image.h"
#include "render/scene_renderer.h"

namespace ifl::render {
namespace {

sim::SceneObject Block(const std::string& name, double x, double y, sim::Rgba rgba) {
  sim::SceneObject o;
  o.name = name;
  o.kind = sim::ObjectKind::kBlock;
  o.color = "custom";
  o.rgba = rgba;
  o.pose = Pose::FromXyzRpy(x, y, sim::kBlockSize / 2, 0, 0, 0);
  return o;
}

// Two blocks of clearly different colours on the table.
sim::Scene TwoBlocks() {
  sim::Scene scene;
  scene.objects.push_back(Block("red_block", 0.10, -0.50, {0.90, 0.10, 0.10, 1.0}));
  scene.objects.push_back(Block("blue_block", -0.12, -0.62, {0.10, 0.20, 0.90, 1.0}));
  return scene;
}

// The share of each channel in the pixel's sum: lighting scales a colour, it keeps this.
std::array<double, 3> Chroma(Rgb p) {
  const double sum = double(p.r) + p.g + p.b;
  if (sum == 0) return {0, 0, 0};
  return {p.r / sum, p.g / sum, p.b / sum};
}

template <typename C>
std::array<double, 3> Chroma(const C& rgba) {
  const double r = double(rgba[0]), g = double(rgba[1]), b = double(rgba[2]);
  return {r / (r + g + b), g / (r + g + b), b / (r + g + b)};
}

::testing::AssertionResult HasChroma(Rgb pixel, std::array<double, 3> want, double tol = 0.04) {
  const auto got = Chroma(pixel);
  for (int i = 0; i < 3; ++i) {
    if (std::abs(got[i] - want[i]) > tol) {
      return ::testing::AssertionFailure()
             << "pixel (" << int(pixel.r) << ", " << int(pixel.g) << ", " << int(pixel.b)
             << ") has chroma (" << got[0] << ", " << got[1] << ", " << got[2] << "), want ("
             << want[0] << ", " << want[1] << ", " << want[2] << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

Rgb PixelAt(const Image& image, const std::array<double, 2>& p) {
  return image.At(int(std::floor(p[0])), int(std::floor(p[1])));
}

TEST(RenderTest, AnEmptyTableIsTableColouredInBothViews) {
  auto renderer = SceneRenderer::Create(sim::Scene{}, {.width = 160, .height = 120});
  ASSERT_TRUE(renderer) << renderer.error().ToString();
  for (View view : kViews) {
    auto image = (*renderer)->Render(sim::WorldState{}, view);
    ASSERT_TRUE(image) << image.error().ToString();
    ASSERT_EQ(image->width, 160);
    ASSERT_EQ(image->height, 120);
    // Workspace corners and centre, all on the table.
    for (const Vec3& p : {Vec3(0, -0.5, 0), Vec3(-0.25, -0.75, 0), Vec3(0.25, -0.25, 0)}) {
      const auto px = (*renderer)->Project(p, view);
      ASSERT_TRUE(px);
      ASSERT_GE((*px)[0], 0);
      ASSERT_LT((*px)[0], 160);
      ASSERT_GE((*px)[1], 0);
      ASSERT_LT((*px)[1], 120);
      const Rgb pixel = PixelAt(*image, *px);
      EXPECT_TRUE(HasChroma(pixel, Chroma(kTableRgba)))
          << ViewName(view) << " at " << p.x() << ", " << p.y();
      EXPECT_GT(int(pixel.r), 120) << "lit, not black";
    }
  }
}

TEST(RenderTest, ABlockShowsItsColourAtItsProjectedCentre) {
  const sim::Scene scene = TwoBlocks();
  auto renderer = SceneRenderer::Create(scene);
  ASSERT_TRUE(renderer) << renderer.error().ToString();
  for (View view : kViews) {
    auto image = (*renderer)->Render(InitialState(scene), view);
    ASSERT_TRUE(image) << image.error().ToString();
    for (const sim::SceneObject& o : scene.objects) {
      // The centre of the top face, which both cameras see.
      const Vec3 top = o.pose.position + Vec3(0, 0, sim::kBlockSize / 2);
      const auto px = (*renderer)->Project(top, view);
      ASSERT_TRUE(px);
      EXPECT_TRUE(HasChroma(PixelAt(*image, *px), Chroma(o.rgba), 0.08))
          << o.name << " in the " << ViewName(view) << " view";
      // 8 cm to the side there is only table.
      const auto beside = (*renderer)->Project(o.pose.position + Vec3(0.08, 0, -0.02), view);
      ASSERT_TRUE(beside);
      EXPECT_TRUE(HasChroma(PixelAt(*image, *beside), Chroma(kTableRgba)))
          << "beside " << o.name << " in the " << ViewName(view) << " view";
    }
  }
}

TEST(RenderTest, AMovedBlockIsDrawnWhereTheStatePutsIt) {
  const sim::Scene scene = TwoBlocks();
  auto renderer = SceneRenderer::Create(scene, {.width = 320, .height = 240});
  ASSERT_TRUE(renderer) << renderer.error().ToString();
  sim::WorldState state = InitialState(scene);
  const Vec3 before = state.objects[0].pose.position;
  // The red block now stands on the blue one.
  state.objects[0].pose.position = scene.objects[1].pose.position + Vec3(0, 0, sim::kBlockSize);
  auto image = (*renderer)->Render(state, View::kTop);
  ASSERT_TRUE(image) << image.error().ToString();
  const auto old_place = (*renderer)->Project(before - Vec3(0, 0, 0.02), View::kTop);
  const auto new_top =
      (*renderer)->Project(state.objects[0].pose.position + Vec3(0, 0, 0.02), View::kTop);
  ASSERT_TRUE(old_place && new_top);
  EXPECT_TRUE(HasChroma(PixelAt(*image, *old_place), Chroma(kTableRgba)));
  EXPECT_TRUE(HasChroma(PixelAt(*image, *new_top), Chroma(scene.objects[0].rgba), 0.08));
}

TEST(RenderTest, TheSameInputGivesTheSamePixels) {
  const sim::Scene scene = TwoBlocks();
  auto first = SceneRenderer::Create(scene, {.width = 320, .height = 240});
  ASSERT_TRUE(first) << first.error().ToString();
  const std::vector<Marker> markers = {{Vec3(0.0, -0.4, 0.1), {0.1f, 0.8f, 0.2f, 0.8f}, 0.01}};
  auto a = (*first)->Render(InitialState(scene), View::kFront, markers);
  auto b = (*first)->Render(InitialState(scene), View::kFront, markers);
  ASSERT_TRUE(a && b);
  EXPECT_TRUE(*a == *b) << "two renders by one renderer differ";
  first->reset();
  auto second = SceneRenderer::Create(scene, {.width = 320, .height = 240});
  ASSERT_TRUE(second) << second.error().ToString();
  auto c = (*second)->Render(InitialState(scene), View::kFront, markers);
  ASSERT_TRUE(c);
  EXPECT_TRUE(*a == *c) << "a new renderer draws different pixels";
  auto png_a = EncodePng(*a), png_c = EncodePng(*c);
  ASSERT_TRUE(png_a && png_c);
  EXPECT_EQ(*png_a, *png_c);
  // The marker is drawn: without it the picture differs.
  auto plain = (*second)->Render(InitialState(scene), View::kFront);
  ASSERT_TRUE(plain);
  EXPECT_FALSE(*plain == *c);
}

TEST(RenderTest, AStateNamingAnUnknownObjectIsAnError) {
  auto renderer = SceneRenderer::Create(TwoBlocks(), {.width = 64, .height = 48});
  ASSERT_TRUE(renderer) << renderer.error().ToString();
  sim::WorldState state;
  state.objects.push_back({"object_9", Pose::Identity()});
  auto image = (*renderer)->Render(state, View::kTop);
  ASSERT_FALSE(image);
  EXPECT_NE(image.error().message.find("object_9"), std::string::npos);
  EXPECT_FALSE(SceneRenderer::Create(sim::Scene{}, {.width = 0, .height = 10}));
  EXPECT_FALSE(ParseView("side"));
}

TEST(RenderTest, PngRoundTripsAndBadBytesAreAnError) {
  Image image{3, 2, {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30, 40, 50, 60, 70, 80, 90}};
  auto png = EncodePng(image);
  ASSERT_TRUE(png);
  EXPECT_EQ(png->substr(1, 3), "PNG");
  auto back = DecodePng(*png, "mem");
  ASSERT_TRUE(back) << back.error().ToString();
  EXPECT_TRUE(*back == image);
  auto bad = DecodePng("not a png", "x.png");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().where, "x.png");
}

// The drawing canvas (cairo): an obstacle's colour at its centre, a stroke's colour at its
// middle, white canvas elsewhere; SVG and PNG the same for the same canvas.
Canvas TwoObstaclesAndAStroke() {
  Canvas c;
  c.obstacles.push_back({"obstacle_0", 25.0, 70.0, 8.0, {1.0, 0.0, 0.0}});
  c.obstacles.push_back({"obstacle_1", 70.0, 30.0, 5.0, {0.0, 0.0, 1.0}});
  c.lines.push_back({10.0, 10.0, 90.0, 10.0});
  return c;
}

Rgb CanvasAt(const Image& image, const Canvas& canvas, double x, double y, int size) {
  const auto [col, row] = CanvasPixel(canvas, x, y, {.size = size});
  return image.At(int(std::lround(col)), int(std::lround(row)));
}

TEST(CanvasTest, ObstaclesAndStrokesAreWhereTheCanvasPutsThem) {
  const Canvas canvas = TwoObstaclesAndAStroke();
  auto image = CanvasImage(canvas, {.size = 200});
  ASSERT_TRUE(image.has_value()) << image.error().ToString();
  EXPECT_EQ(image->width, 200);
  EXPECT_EQ(image->height, 200);
  EXPECT_EQ(CanvasAt(*image, canvas, 25.0, 70.0, 200), (Rgb{255, 0, 0}));
  EXPECT_EQ(CanvasAt(*image, canvas, 70.0, 30.0, 200), (Rgb{0, 0, 255}));
  // The stroke along y = 10: the darkest pixel of the column at x = 53 within a pixel of it.
  const auto [col, row] = CanvasPixel(canvas, 53.0, 10.0, {.size = 200});
  int darkest = 3 * 255;
  for (int r = int(row) - 1; r <= int(row) + 2; ++r) {
    const Rgb p = image->At(int(col), r);
    darkest = std::min(darkest, int(p.r) + p.g + p.b);
  }
  // (a 1.5-pixel stroke between pixel rows: partly covered pixels, still far from the white 765)
  EXPECT_LT(darkest, 400) << "the stroke is dark";
  EXPECT_EQ(CanvasAt(*image, canvas, 55.0, 55.0, 200), (Rgb{255, 255, 255}));  // empty canvas
  // y runs up: the obstacle at y = 70 is in the upper half of the picture.
  EXPECT_LT(CanvasPixel(canvas, 25.0, 70.0, {.size = 200})[1], 100.0);
}

TEST(CanvasTest, TheSameCanvasGivesTheSameBytes) {
  const Canvas canvas = TwoObstaclesAndAStroke();
  auto a = CanvasImage(canvas), b = CanvasImage(canvas);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
  auto svg = CanvasSvg(canvas), again = CanvasSvg(canvas);
  ASSERT_TRUE(svg && again);
  EXPECT_EQ(*svg, *again);
  EXPECT_NE(svg->find("<svg"), std::string::npos);
  EXPECT_NE(svg->find("480"), std::string::npos);  // the default size
  Canvas empty = canvas;
  empty.lines.clear();
  EXPECT_NE(*CanvasImage(empty), *a);
  EXPECT_FALSE(CanvasImage(canvas, {.size = 4}).has_value());
}

}  // namespace
}  // namespace ifl::render
