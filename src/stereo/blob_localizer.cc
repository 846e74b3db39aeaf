#include "stereo/blob_localizer.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace smart {

Blob BlobLocalizer::find(const cv::Mat& bgr, cv::Point2d seed_px) {
  Blob b;
  const cv::Point seed(static_cast<int>(std::lround(seed_px.x)),
                       static_cast<int>(std::lround(seed_px.y)));
  if (seed.x < 1 || seed.y < 1 || seed.x >= bgr.cols - 1 || seed.y >= bgr.rows - 1) return b;
  mask_.create(bgr.rows + 2, bgr.cols + 2, CV_8UC1);
  mask_.setTo(0);
  const int t = params_.step_tolerance;
  cv::Rect box;
  // Floating range: each pixel is compared with its filled neighbour, so smooth shading is
  // followed while a silhouette's step stops the fill. Mask only: the image is not touched.
  const int area = cv::floodFill(bgr, mask_, seed, cv::Scalar(), &box, cv::Scalar(t, t, t),
                                 cv::Scalar(t, t, t), 4 | (255 << 8) | cv::FLOODFILL_MASK_ONLY);
  b.area = area;
  b.box = box;
  if (area < params_.min_area_px || area > params_.max_area_fraction * bgr.total()) return b;
  if (box.x <= 0 || box.y <= 0 || box.x + box.width >= bgr.cols || box.y + box.height >= bgr.rows)
    return b;
  const cv::Mat region_mask = mask_(cv::Rect(box.x + 1, box.y + 1, box.width, box.height));
  const cv::Moments m = cv::moments(region_mask, true);
  if (m.m00 <= 0) return b;
  b.centroid = {box.x + m.m10 / m.m00, box.y + m.m01 / m.m00};
  b.mean_color = cv::mean(bgr(box), region_mask);
  b.valid = true;
  return b;
}

bool blobsAgree(const Blob& a, const Blob& b, double max_area_ratio, double max_color_distance) {
  if (!a.valid || !b.valid) return false;
  const double ratio = a.area > b.area ? a.area / b.area : b.area / a.area;
  const cv::Scalar d = a.mean_color - b.mean_color;
  return ratio <= max_area_ratio && std::sqrt(d.dot(d)) <= max_color_distance;
}

}  // namespace smart
