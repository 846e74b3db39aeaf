// Saliency speed (issue 3): the whole map per model and size, its stages one by one, the scan
// path, and OpenCV's StaticSaliencyFineGrained on the same image as the peer. One thread.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/saliency.hpp>

#include "core/image_io.h"
#include "saliency/center_surround.h"
#include "saliency/feature_extraction.h"
#include "saliency/gaussian_pyramid.h"
#include "saliency/ica_integration.h"
#include "saliency/motion_conspicuity.h"
#include "saliency/saliency_map_builder.h"
#include "saliency/scan_path.h"
#include "saliency/symmetry_map.h"

namespace smart {
namespace {

// The README's photograph (tests/data/coffee.png, CC0) resized to width x height.
cv::Mat benchImage(int width, int height) {
  cv::setNumThreads(1);
  static const cv::Mat photo = readColorImage(projectDataDir() / "tests" / "data" / "coffee.png");
  cv::Mat image;
  cv::resize(photo, image, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  return image;
}

void setPixelCounters(benchmark::State& state, int width, int height) {
  state.counters["pixels"] = width * height;
  state.counters["ns_per_pixel"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * width * height,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

void BM_SaliencyMap(benchmark::State& state, SaliencyModel model) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const cv::Mat image = benchImage(w, h);
  SaliencyParams params;
  params.model = model;
  SaliencyMapBuilder builder(params);
  SaliencyMaps maps;
  builder.compute(image, maps);  // first call allocates the buffers
  for (auto _ : state) {
    builder.compute(image, maps);
    benchmark::DoNotOptimize(maps.saliency.data);
  }
  setPixelCounters(state, w, h);
}

void BM_FineGrainedPeer(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const cv::Mat image = benchImage(w, h);
  auto peer = cv::saliency::StaticSaliencyFineGrained::create();
  cv::Mat map;
  peer->computeSaliency(image, map);
  for (auto _ : state) {
    peer->computeSaliency(image, map);
    benchmark::DoNotOptimize(map.data);
  }
  setPixelCounters(state, w, h);
}

#define SMART_SIZES Args({160, 120})->Args({320, 240})->Args({640, 480})->Args({1280, 960})
BENCHMARK_CAPTURE(BM_SaliencyMap, icos_ica, SaliencyModel::IcosIca)
    ->SMART_SIZES->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FineGrainedPeer)->SMART_SIZES->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SaliencyMap, icos, SaliencyModel::Icos)
    ->Args({320, 240})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SaliencyMap, ico, SaliencyModel::Ico)
    ->Args({320, 240})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond);

// The stages at 320x240, in pipeline order.
struct Stages {
  cv::Mat image = benchImage(320, 240);
  cv::Mat level1, level2_u8, level2;
  GaussianPyramid pyramid;
  FeatureExtractor extractor;
  std::array<LevelFeatures, kPyramidLevels> features;
  Stages() {
    pyramidStage();
    featureStage();
  }
  void pyramidStage() {
    cv::pyrDown(image, level1);
    cv::pyrDown(level1, level2_u8);
    level2_u8.convertTo(level2, CV_32F, 1.0 / 255);
    pyramid.build(level2, kPyramidLevels - kMapLevel);
  }
  void featureStage() {
    for (int l = kMapLevel; l < kPyramidLevels; ++l)
      extractor.compute(pyramid[l - kMapLevel], features[l], l <= kCoarsestSurround, true);
  }
};

void BM_SaliencyStage_Pyramid(benchmark::State& state) {
  Stages s;
  for (auto _ : state) s.pyramidStage();
}
void BM_SaliencyStage_Features(benchmark::State& state) {
  Stages s;
  for (auto _ : state) s.featureStage();
}
void BM_SaliencyStage_CenterSurroundIntensity(benchmark::State& state) {
  Stages s;
  CenterSurround csdn;
  cv::Mat diff, acc(s.features[kMapLevel].intensity.size(), CV_32FC1);
  for (auto _ : state) {
    acc.setTo(0);
    for (int c : kCenterLevels)
      for (int d : kSurroundDeltas) {
        csdn.difference(s.features[c].intensity, s.features[c + d].intensity, diff);
        csdn.normalize(diff);
        csdn.addAtScale(diff, acc);
      }
    csdn.normalize(acc);
  }
}
// Argument 1: with the figure-and-ground gate (SaliencyParams::symmetry_figure_gate).
void BM_SaliencyStage_SymmetryNetwork(benchmark::State& state) {
  Stages s;
  SymmetryNetwork network;
  std::array<cv::Mat, kPyramidLevels> out;
  const bool gate = state.range(0) != 0;
  for (auto _ : state)
    for (int l = kMapLevel; l <= kCoarsestSurround; ++l)
      network.compute(s.features[l].orientation, s.features[l + 1].orientation,
                      s.features[l + 2].orientation, out[l], gate ? &s.features[l] : nullptr);
}
void BM_SaliencyStage_IcaEq1(benchmark::State& state) {
  SaliencyParams params;
  params.model = SaliencyModel::Icos;
  SaliencyMapBuilder builder(params);
  SaliencyMaps maps;
  builder.compute(benchImage(320, 240), maps);
  IcaIntegrator ica(readIcaFilters(defaultIcaFilterFile()));
  cv::Mat sm;
  for (auto _ : state)
    ica.apply({&maps.intensity, &maps.orientation, &maps.symmetry, &maps.color}, sm);
}
void BM_SaliencyStage_ScanPath5(benchmark::State& state) {
  SaliencyMapBuilder builder(SaliencyParams{});
  SaliencyMaps maps;
  builder.compute(benchImage(320, 240), maps);
  ScanPath path;
  for (auto _ : state) {
    path.reset(maps, ScanPathParams{});
    for (int i = 0; i < 5; ++i) benchmark::DoNotOptimize(path.next());
  }
}
// The motion map of one eye (not in the paper): a frame kept per control frame (two pyrDowns and
// the grey), and the map of a search frame against two references turned 1 and 2 degrees away.
void BM_MotionMap_AddFrame(benchmark::State& state) {
  const cv::Mat image = benchImage(320, 240);
  const PinholeCamera camera = PinholeCamera::fromVerticalFov(0.67, 320, 240);
  MotionConspicuity motion;
  double t = 0;
  for (auto _ : state) {
    motion.addFrame(image, Eigen::Isometry3d::Identity(), camera, t);
    t += 0.02;
  }
}
void BM_MotionMap_Compute(benchmark::State& state) {
  const cv::Mat image = benchImage(320, 240);
  const PinholeCamera camera = PinholeCamera::fromVerticalFov(0.67, 320, 240);
  MotionConspicuity motion;
  for (int k = 0; k < 3; ++k) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(0.0175 * (2 - k), Eigen::Vector3d::UnitY()).matrix();
    motion.addFrame(image, pose, camera, 0.1 * k);
  }
  cv::Mat m;
  for (auto _ : state) benchmark::DoNotOptimize(motion.compute(m));
}
BENCHMARK(BM_SaliencyStage_Pyramid)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SaliencyStage_Features)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SaliencyStage_CenterSurroundIntensity)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SaliencyStage_SymmetryNetwork)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SaliencyStage_IcaEq1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SaliencyStage_ScanPath5)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MotionMap_AddFrame)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MotionMap_Compute)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace smart
