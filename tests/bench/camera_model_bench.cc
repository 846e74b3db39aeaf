// The camera model's per-frame cost on the 320x240 eye (50 degrees horizontal, the typical
// preset's nominal lens): the distortion remap from its wide render, the sensor (gains,
// vignetting, read and shot noise) and a 10 px motion blur; docs/CAMERAS.md has the figures.
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "camera/camera_model.h"
#include "camera/distortion_remap.h"
#include "camera/motion_blur.h"
#include "camera/sensor_model.h"

namespace smart {
namespace {

LensModel cameraBenchTypicalLens() {
  LensModel lens;
  lens.pinhole = PinholeCamera::fromHorizontalFov(50.0 * M_PI / 180.0, 320, 240);
  const CameraModelParams p = cameraPreset("typical");
  lens.distortion = {p.k1, p.k2, p.k3, p.p1, p.p2};
  return lens;
}

cv::Mat cameraBenchImage(int width, int height) {
  cv::Mat img(height, width, CV_8UC3);
  cv::randu(img, 0, 256);
  return img;
}

// Arg: OpenCV's thread count for cv::remap (1: one core; 0: OpenCV's default).
void BM_DistortionRemapColor(benchmark::State& state) {
  const int threads_before = cv::getNumThreads();
  if (state.range(0) > 0) cv::setNumThreads(static_cast<int>(state.range(0)));
  const DistortionRemap remap(cameraBenchTypicalLens(), 4096, 4096);
  const cv::Mat wide = cameraBenchImage(remap.wide().camera.width, remap.wide().camera.height);
  cv::Mat out;
  for (auto _ : state) {
    remap.remapColor(wide, out);
    benchmark::DoNotOptimize(out.data);
  }
  state.SetLabel("wide " + std::to_string(wide.cols) + "x" + std::to_string(wide.rows) +
                 " -> 320x240, " + std::to_string(cv::getNumThreads()) + " OpenCV thread(s)");
  cv::setNumThreads(threads_before);
}
BENCHMARK(BM_DistortionRemapColor)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

void BM_SensorModel(benchmark::State& state) {
  const CameraModelParams p = cameraPreset("typical");
  SensorParams s;
  s.read_noise_sigma = p.read_noise_sigma;
  s.shot_noise_gain = p.shot_noise_gain;
  s.vignetting = p.vignetting;
  s.exposure_gain = 1.05;
  s.white_balance_bgr = {0.98, 1.0, 1.03};
  SensorModel sensor(s, {320, 240}, 1);
  const cv::Mat source = cameraBenchImage(320, 240);
  cv::Mat img = source.clone();
  for (auto _ : state) {
    state.PauseTiming();
    source.copyTo(img);
    state.ResumeTiming();
    sensor.apply(img);
    benchmark::DoNotOptimize(img.data);
  }
}
BENCHMARK(BM_SensorModel)->Unit(benchmark::kMicrosecond);

void BM_MotionBlur10px(benchmark::State& state) {
  MotionBlur blur;
  const cv::Mat source = cameraBenchImage(320, 240);
  cv::Mat img = source.clone();
  const double dx = state.range(0) == 0 ? 10.0 : 6.0, dy = state.range(0) == 0 ? 0.0 : 8.0;
  for (auto _ : state) {
    state.PauseTiming();
    source.copyTo(img);
    state.ResumeTiming();
    blur.apply(img, dx, dy);
    benchmark::DoNotOptimize(img.data);
  }
  state.SetLabel(state.range(0) == 0 ? "horizontal (10, 0)" : "diagonal (6, 8)");
}
BENCHMARK(BM_MotionBlur10px)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace smart
