// Milliseconds per 640x480 frame of the twin's scenes (render + read-back; PNG encoding
// separately), on the software GL of OSMesa.
//   cmake --preset release && cmake --build --preset release --target bench_render
//   build-release/bench/render/bench_render
#include <benchmark/benchmark.h>

#include <map>

#include "core/check.h"
#include "domains/task_registry.h"
#include "render/scene_renderer.h"

namespace ifl::render {
namespace {

std::unique_ptr<SceneRenderer> Renderer(const char* task, const sim::Scene** scene_out) {
  static std::map<std::string, sim::Scene> scenes;
  auto scene = domains::FindTask(task)->SceneForSeed(1);
  IFL_CHECK(scene.has_value(), "no scene");
  scenes[task] = *scene;
  *scene_out = &scenes[task];
  auto r = SceneRenderer::Create(*scene, {.width = 640, .height = 480});
  IFL_CHECK(r.has_value(), "{}", r.error().ToString());
  return std::move(*r);
}

void BM_RenderFrame(benchmark::State& state, const char* task, View view) {
  const sim::Scene* scene = nullptr;
  auto renderer = Renderer(task, &scene);
  const sim::WorldState initial = InitialState(*scene);
  for (auto _ : state) {
    auto image = renderer->Render(initial, view);
    benchmark::DoNotOptimize(image);
  }
}
BENCHMARK_CAPTURE(BM_RenderFrame, pyramid_front, "pyramid", View::kFront)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFrame, pyramid_top, "pyramid", View::kTop)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderFrame, ycb_packing_front, "ycb-packing", View::kFront)
    ->Unit(benchmark::kMillisecond);

void BM_EncodePng(benchmark::State& state) {
  const sim::Scene* scene = nullptr;
  auto renderer = Renderer("pyramid", &scene);
  auto image = renderer->Render(InitialState(*scene), View::kFront);
  IFL_CHECK(image.has_value(), "render failed");
  for (auto _ : state) {
    auto png = EncodePng(*image);
    benchmark::DoNotOptimize(png);
  }
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond);

void BM_CreateRenderer(benchmark::State& state) {
  const sim::Scene* scene = nullptr;
  for (auto _ : state) {
    auto renderer = Renderer("pyramid", &scene);
    benchmark::DoNotOptimize(renderer);
  }
}
BENCHMARK(BM_CreateRenderer)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace ifl::render

BENCHMARK_MAIN();
