// Rendering benchmarks: 1280×720 frames of the reference scene through OSMesa (the scene
// built, tessellated, drawn and read back; PNG compression excluded and measured apart).
// Target: >= 30 frames per second on the 2-core reference machine.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "towsim/render/image.h"
#include "towsim/render/models.h"
#include "towsim/render/osmesa_renderer.h"
#include "towsim/render/scene_builder.h"
#include "towsim/render/timeline.h"
#include "towsim/scene/scene.h"

namespace {

struct Frames {
  towsim::SceneDef scene = towsim::DefaultScene();
  towsim::render::SystemView view{scene};
  towsim::render::SystemModels models =
      towsim::render::LoadSystemModels(towsim::render::DefaultModelsDir());
  // One second of states at 25 fps, late in free towing.
  std::vector<towsim::Sample> samples =
      towsim::render::SimulateAt(scene, towsim::render::FrameTimes(90.0, 91.0, 25.0));

  towsim::render::DrawList List(std::size_t i, towsim::render::CameraKind camera) const {
    const towsim::render::SystemPose pose = view.PoseOf(samples[i % samples.size()]);
    const auto cam = towsim::render::MakeCamera(view, pose, camera, 1280.0 / 720.0);
    return towsim::render::BuildDrawList(towsim::render::BuildVisualScene(
        view, models, pose, cam, 1280, 720, towsim::render::StateOverlay(pose.sample)));
  }
};

void BM_RenderFrame1280x720(benchmark::State& state) {
  const Frames f;
  const auto camera = static_cast<towsim::render::CameraKind>(state.range(0));
  towsim::render::OsMesaRenderer renderer(1280, 720);
  towsim::render::Image image;
  std::size_t i = 0;
  for (auto _ : state) {
    renderer.Render(f.List(i++, camera), &image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(renderer.Describe());
}
BENCHMARK(BM_RenderFrame1280x720)
    ->ArgName("camera")
    ->Arg(static_cast<int>(towsim::render::CameraKind::kSide))
    ->Arg(static_cast<int>(towsim::render::CameraKind::kFollow))
    ->Arg(static_cast<int>(towsim::render::CameraKind::kOrbit))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_WritePng1280x720(benchmark::State& state) {
  const Frames f;
  towsim::render::OsMesaRenderer renderer(1280, 720);
  const towsim::render::Image image = renderer.Render(f.List(0, towsim::render::CameraKind::kSide));
  const std::string path =
      (std::filesystem::temp_directory_path() / "towsim_bench_frame.png").string();
  for (auto _ : state) towsim::render::WritePng(image, path);
  std::filesystem::remove(path);
}
BENCHMARK(BM_WritePng1280x720)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
