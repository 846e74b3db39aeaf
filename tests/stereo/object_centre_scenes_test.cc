// ObjectCentreFinder on the objects of generated scenes (the evaluation's kinds: balls, boxes,
// cards, capsules, cylinders, ellipsoids; plain, two-coloured, checkered, speckled), from each
// object's rim in the left image with the true disparity: how far the found middle lies from the
// silhouette's centroid (segmentation truth). SMART_OBJECT_CENTRE_DUMP=1 prints each rim whose
// grown silhouette's middle is over 5 px off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <opencv2/imgproc.hpp>

#include "eval/paper_scenes.h"
#include "sim/egl_context.h"
#include "sim/scene_generator.h"
#include "stereo/object_centre.h"
#include "support/scene_files.h"

namespace smart {
namespace {

using test::Silhouette;
using test::silhouetteOf;

struct Probe {
  std::string kind;
  double error_px = 1e9;  // found middle to the silhouette's centroid (1e9: none found)
  bool filled = false;
};

// Objects whole in both views, with room around them (not cut by the border or hidden by a nearer
// object: their silhouette's pixels fill most of the box around their row extent).
std::vector<Probe> probeScene(unsigned seed, ObjectCentreFinder& finder) {
  ScratchDir dir("object-centre-scenes");
  SceneGeneratorOptions g;
  g.seed = seed;
  g.objects = 8;
  const RenderedView view =
      renderRestView(writeGeneratedScene(dir.path(), "scene.xml", g), 320, 240);
  const cv::Mat& seg_l = view.frame.left.segmentation;
  const cv::Mat& seg_r = view.frame.right.segmentation;
  std::vector<int> ids;
  for (int y = 0; y < seg_l.rows; ++y)
    for (int x = 0; x < seg_l.cols; ++x) {
      const int id = seg_l.at<uint16_t>(y, x);
      if (id > 0 && std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    }
  std::vector<Probe> out;
  for (const int id : ids) {
    const Silhouette l = silhouetteOf(seg_l, id), r = silhouetteOf(seg_r, id);
    if (l.pixels < 60 || r.pixels < 60) continue;
    const cv::Rect box_l = cv::boundingRect(seg_l == id), box_r = cv::boundingRect(seg_r == id);
    const cv::Rect image(2, 2, seg_l.cols - 4, seg_l.rows - 4);
    if ((box_l & image) != box_l || (box_r & image) != box_r) continue;
    if (std::abs(l.pixels - r.pixels) > 0.15 * l.pixels) continue;  // hidden from one eye in part
    const std::string kind = leftClassAt(view, l.centroid.x, l.centroid.y);
    const cv::Point2d disparity = r.centroid - l.centroid;
    for (const cv::Point2d& rim : {l.left_edge, l.right_edge}) {
      const ObjectCentre c =
          finder.find(view.frame.left.color, view.frame.right.color, rim, rim + disparity, 32, 320);
      Probe p;
      p.kind = kind;
      p.filled = c.valid && c.filled;
      if (c.valid) p.error_px = std::hypot(c.master.x - l.centroid.x, c.master.y - l.centroid.y);
      if (std::getenv("SMART_OBJECT_CENTRE_DUMP") && p.filled && p.error_px > 5)
        std::printf("seed %u %s rim (%.0f, %.0f) centroid (%.1f, %.1f) found (%.1f, %.1f) r %.1f\n",
                    seed, kind.c_str(), rim.x, rim.y, l.centroid.x, l.centroid.y, c.master.x,
                    c.master.y, c.radius_px);
      out.push_back(p);
    }
  }
  return out;
}

double quantileOf(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1) + 0.5)];
}

TEST(ObjectCentreOnGeneratedScenes, FindsTheMiddleOfMostObjectsFromTheirRim) {
  sharedEglContext();
  ObjectCentreFinder finder;
  std::map<std::string, std::vector<double>> errors;
  std::map<std::string, int> filled;
  std::vector<double> all, all_filled, all_unfilled;
  for (unsigned seed = 1; seed <= 24; ++seed)
    for (const Probe& p : probeScene(seed, finder)) {
      errors[p.kind].push_back(p.error_px);
      filled[p.kind] += p.filled;
      all.push_back(p.error_px);
      (p.filled ? all_filled : all_unfilled).push_back(p.error_px);
    }
  std::printf("filled %zu: median %.2f, 75th %.2f; not filled %zu: median %.2f, 75th %.2f\n",
              all_filled.size(), quantileOf(all_filled, 0.5), quantileOf(all_filled, 0.75),
              all_unfilled.size(), quantileOf(all_unfilled, 0.5), quantileOf(all_unfilled, 0.75));
  for (const auto& [kind, e] : errors)
    std::printf(
        "%-10s %3zu rims (%d filled): median %.2f px, 75th %.2f px, 90th %.2f px, over 3 px %zu\n",
        kind.c_str(), e.size(), filled[kind], quantileOf(e, 0.5), quantileOf(e, 0.75),
        quantileOf(e, 0.9),
        static_cast<size_t>(std::count_if(e.begin(), e.end(), [](double x) { return x > 3; })));
  std::printf("all        %3zu rims: median %.2f px, 75th %.2f px, 90th %.2f px\n", all.size(),
              quantileOf(all, 0.5), quantileOf(all, 0.75), quantileOf(all, 0.9));
  ASSERT_GT(all.size(), 100u);
  // Without merging an object's colour regions (a checkered card, a box's faces, a ball's cap)
  // these were 2.49 px and 5.13 px: the middle of one square, face or cap.
  EXPECT_LE(quantileOf(all, 0.5), 1.5);
  EXPECT_LE(quantileOf(all_filled, 0.75), 4.0);
}

}  // namespace
}  // namespace smart
