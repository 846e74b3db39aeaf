// Rendering speed: one stereo pair (colour + depth, both eyes) of the table-top scene.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/image_io.h"
#include "sim/egl_context.h"
#include "sim/mujoco_head.h"
#include "sim/stereo_renderer.h"

namespace smart {
namespace {

void BM_StereoRender(benchmark::State& state, unsigned channels) {
  EglContext* gl = &sharedEglContext();
  MujocoHead head(projectDataDir() / "scenes" / "table_top.xml");
  StereoRenderer renderer(head, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  StereoFrame frame;
  renderer.render(frame, channels);  // warm up: first frame uploads textures
  for (auto _ : state) {
    renderer.render(frame, channels);
    benchmark::DoNotOptimize(frame.left.color.data);
  }
  state.SetLabel(gl->platform());
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_StereoRender, color_depth, kRenderColor | kRenderDepth)
    ->Args({320, 240})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_StereoRender, color_depth_segmentation, kRenderAll)
    ->Args({320, 240})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace smart
