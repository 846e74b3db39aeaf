#include "stereo/blob_localizer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace smart {
namespace {

// How far beyond the outline the surroundings are sampled: past the pixel the edge blurs.
constexpr int kBeyondPx = 2;
// How much more unlike (BGR distance) the surroundings beyond a cut side are in the two images
// than beyond the face's own silhouette, on top of what the two cameras' colours differ anyway.
constexpr double kCutSurroundingContrast = 20;

double colourDistance(const cv::Scalar& a, const cv::Scalar& b) {
  const cv::Scalar d = a - b;
  return std::sqrt(d.dot(d));
}

// Blob::side and Blob::beyond from the region's mask (box-sized, 255 inside) in bgr.
void measureOutline(const cv::Mat& bgr, const cv::Mat& region_mask, const cv::Rect& box, Blob& b) {
  double sum[4] = {0, 0, 0, 0};
  int count[4] = {0, 0, 0, 0};
  cv::Scalar colour[4];
  int seen[4] = {0, 0, 0, 0};
  const auto addBeyond = [&](int s, int x, int y) {
    if (x < 0 || y < 0 || x >= bgr.cols || y >= bgr.rows) return;
    const cv::Vec3b& c = bgr.at<cv::Vec3b>(y, x);
    colour[s] += cv::Scalar(c[0], c[1], c[2]);
    ++seen[s];
  };
  for (int r = 0; r < region_mask.rows; ++r) {
    const uchar* row = region_mask.ptr<uchar>(r);
    int lo = -1, hi = -1;
    for (int c = 0; c < region_mask.cols; ++c)
      if (row[c]) {
        if (lo < 0) lo = c;
        hi = c;
      }
    if (lo < 0) continue;
    sum[0] += box.x + lo, ++count[0];
    sum[1] += box.x + hi, ++count[1];
    addBeyond(0, box.x + lo - kBeyondPx, box.y + r);
    addBeyond(1, box.x + hi + kBeyondPx, box.y + r);
  }
  for (int c = 0; c < region_mask.cols; ++c) {
    int lo = -1, hi = -1;
    for (int r = 0; r < region_mask.rows; ++r)
      if (region_mask.at<uchar>(r, c)) {
        if (lo < 0) lo = r;
        hi = r;
      }
    if (lo < 0) continue;
    sum[2] += box.y + lo, ++count[2];
    sum[3] += box.y + hi, ++count[3];
    addBeyond(2, box.x + c, box.y + lo - kBeyondPx);
    addBeyond(3, box.x + c, box.y + hi + kBeyondPx);
  }
  for (int s = 0; s < 4; ++s) {
    b.side[s] = count[s] > 0 ? sum[s] / count[s] : 0;
    b.beyond[s] = seen[s] > 0 ? colour[s] * (1.0 / seen[s]) : cv::Scalar();
  }
}

}  // namespace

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
  // Only what correspondingBlobPoints needs: kept out of the per-frame track when it is off.
  if (params_.cut_correspondence) measureOutline(bgr, region_mask, box, b);
  b.valid = true;
  return b;
}

std::array<cv::Point2d, 2> correspondingBlobPoints(const std::array<Blob, 2>& blobs,
                                                   double tolerance_px, double tolerance_share) {
  std::array<cv::Point2d, 2> p = {blobs[0].centroid, blobs[1].centroid};
  // Axis 0: x from the left and right sides; axis 1: y from the top and bottom.
  for (int axis = 0; axis < 2; ++axis) {
    const int lo = 2 * axis, hi = lo + 1;
    const double extent[2] = {blobs[0].side[hi] - blobs[0].side[lo],
                              blobs[1].side[hi] - blobs[1].side[lo]};
    const double larger = std::max(extent[0], extent[1]);
    if (std::abs(extent[0] - extent[1]) <= std::max(tolerance_px, tolerance_share * larger))
      continue;
    // A face seen at a slant is narrower in one eye, yet it is seen against the same things on
    // both sides there: only one side with another surrounding in the two images is a cut.
    const double unlike_hi = colourDistance(blobs[0].beyond[hi], blobs[1].beyond[hi]);
    const double unlike_lo = colourDistance(blobs[0].beyond[lo], blobs[1].beyond[lo]);
    if (std::abs(unlike_hi - unlike_lo) < std::min(unlike_hi, unlike_lo) + kCutSurroundingContrast)
      continue;
    const double half_shared = 0.5 * std::min(extent[0], extent[1]);
    const bool from_hi = unlike_hi < unlike_lo;
    for (int e = 0; e < 2; ++e) {
      const double at = from_hi ? blobs[e].side[hi] - half_shared : blobs[e].side[lo] + half_shared;
      (axis == 0 ? p[e].x : p[e].y) = at;
    }
  }
  return p;
}

std::array<cv::Point2d, 2> BlobLocalizer::pointsOf(const std::array<Blob, 2>& blobs) const {
  if (params_.cut_correspondence) return correspondingBlobPoints(blobs);
  return {blobs[0].centroid, blobs[1].centroid};
}

bool blobsAgree(const Blob& a, const Blob& b, double max_area_ratio, double max_color_distance) {
  if (!a.valid || !b.valid) return false;
  const double ratio = a.area > b.area ? a.area / b.area : b.area / a.area;
  return ratio <= max_area_ratio &&
         colourDistance(a.mean_color, b.mean_color) <= max_color_distance;
}

}  // namespace smart
