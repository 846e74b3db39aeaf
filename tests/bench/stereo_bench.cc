// ObjectCentreFinder's cost from an object's rim at rest, the fixation-time call
// (window 32 px, silhouette grown over the whole image), with and without merging an object's
// adjacent colour regions (Arg 1 / 0).
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/image_io.h"
#include "eval/paper_scenes.h"
#include "sim/egl_context.h"
#include "sim/mujoco_head.h"
#include "sim/scene_generator.h"
#include "sim/stereo_renderer.h"
#include "stereo/object_centre.h"

namespace smart {
namespace {

// The rightmost pixel of object `name` on its centroid's row in the left image, and the disparity
// of its centroid.
struct Rim {
  cv::Point2d left, right;
};

Rim rimOf(const MujocoHead& head, const StereoFrame& frame, const std::string& name) {
  int id = -1;
  for (const SceneObject& o : head.objects())
    if (o.name == name) id = o.id;
  auto centroid = [&](const cv::Mat& seg) {
    const cv::Moments m = cv::moments(seg == id, true);
    return cv::Point2d(m.m10 / m.m00, m.m01 / m.m00);
  };
  const cv::Point2d cl = centroid(frame.left.segmentation), cr = centroid(frame.right.segmentation);
  int x = static_cast<int>(cl.x);
  const int y = static_cast<int>(std::lround(cl.y));
  while (x + 1 < frame.left.segmentation.cols &&
         frame.left.segmentation.at<uint16_t>(y, x + 1) == id)
    ++x;
  return {{double(x), double(y)}, cv::Point2d(x, y) + (cr - cl)};
}

void BM_ObjectCentre(benchmark::State& state, const char* scene, const char* object) {
  sharedEglContext();
  ScratchDir dir("object-centre-bench");
  SceneGeneratorOptions g;
  g.seed = 1;
  g.objects = 8;
  const std::filesystem::path file = std::string(scene) == "generated_1"
                                         ? writeGeneratedScene(dir.path(), "scene.xml", g)
                                         : projectDataDir() / "scenes" / scene;
  MujocoHead head(file);
  StereoRenderer renderer(head, 320, 240);
  StereoFrame frame;
  renderer.render(frame, kRenderAll);
  const Rim rim = rimOf(head, frame, object);
  ObjectCentreParams params;
  params.merge_segments = state.range(0) != 0;
  ObjectCentreFinder finder(params);
  for (auto _ : state) {
    const ObjectCentre c =
        finder.find(frame.left.color, frame.right.color, rim.left, rim.right, 32, 320);
    benchmark::DoNotOptimize(c.master);
  }
  const ObjectCentre c =
      finder.find(frame.left.color, frame.right.color, rim.left, rim.right, 32, 320);
  state.counters["radius_px"] = c.radius_px;  // the silhouette found: merged or not
}

// Without and with the merge, in microseconds.
void mergeOffAndOn(benchmark::internal::Benchmark* b) {
  b->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
}

BENCHMARK_CAPTURE(BM_ObjectCentre, mug_red, "table_top.xml", "mug_red")->Apply(mergeOffAndOn);
BENCHMARK_CAPTURE(BM_ObjectCentre, box_cereal, "table_top.xml", "box_cereal")->Apply(mergeOffAndOn);
BENCHMARK_CAPTURE(BM_ObjectCentre, book_1, "table_top.xml", "book_1")->Apply(mergeOffAndOn);
BENCHMARK_CAPTURE(BM_ObjectCentre, checkered_card, "generated_1", "card_7")->Apply(mergeOffAndOn);

}  // namespace
}  // namespace smart
