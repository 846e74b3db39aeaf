// ObjectCentreFinder's cost on table_top at rest: from the rim of the red mug and of the plain
// card, the fixation-time call (window 32 px, silhouette grown over the whole image), with and
// without merging an object's adjacent colour regions (Arg 1 / 0).
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/image_io.h"
#include "sim/egl_context.h"
#include "sim/mujoco_head.h"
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

void BM_ObjectCentre(benchmark::State& state, const char* object) {
  sharedEglContext();
  MujocoHead head(projectDataDir() / "scenes" / "table_top.xml");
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
}

BENCHMARK_CAPTURE(BM_ObjectCentre, mug_red, "mug_red")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ObjectCentre, card_plain, "card_plain")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace smart
