// BlobLocalizer: finds the uniformly coloured region (an object's face) around a seed pixel by
// flood fill with a floating colour range and returns its sub-pixel centroid. Plain objects have
// no texture for correlation, but their silhouettes localise them to a fraction of a pixel.
#pragma once

#include <array>
#include <opencv2/core.hpp>

namespace smart {

struct BlobParams {
  int step_tolerance = 8;   // colour difference allowed between neighbouring pixels (floating)
  double min_area_px = 25;  // smaller: too few pixels for a reliable centroid
  double max_area_fraction = 0.08;  // larger share of the image: background (wall, floor, sky)
  // The two eyes' points on a face: correspondingBlobPoints (also where an occluder cuts the
  // face in one eye) or the centroids. Off by default: docs/STEREO.md, session 19, says why.
  bool cut_correspondence = false;
};

struct Blob {
  cv::Point2d centroid;  // pixel centres at integers
  double area = 0;       // pixels
  cv::Rect box;
  cv::Scalar mean_color;  // BGR
  bool valid = false;     // a compact region that does not touch the image border
  // The outline, side by side (left, right, top, bottom): the mean over the rows of the leftmost
  // and rightmost filled pixel, over the columns of the top and bottom one (pixel centres at
  // integers), and the mean colour (BGR) just beyond each side: what the face is seen against.
  // Measured with BlobParams::cut_correspondence only (zero otherwise).
  std::array<double, 4> side{};
  std::array<cv::Scalar, 4> beyond;
  double width() const { return side[1] - side[0]; }
  double height() const { return side[3] - side[2]; }
};

class BlobLocalizer {
 public:
  explicit BlobLocalizer(const BlobParams& params = {}) : params_(params) {}
  // The blob of bgr (CV_8UC3) containing seed; reuses its mask buffer between calls.
  Blob find(const cv::Mat& bgr, cv::Point2d seed);
  // The same point of the face in both eyes' blobs (left, right): correspondingBlobPoints with
  // BlobParams::cut_correspondence, else the centroids.
  std::array<cv::Point2d, 2> pointsOf(const std::array<Blob, 2>& blobs) const;

 private:
  BlobParams params_;
  cv::Mat mask_;
};

// Corresponding points on the two eyes' blobs of one face. Along each axis where the two extents
// agree (within max(tolerance_px, tolerance_share of the larger)), the centroids. Where one is
// shorter (an occluder cuts the face in that eye, or the fill in the other leaked across a
// shading step onto a second face) while only one side is seen against unlike surroundings in
// the two images, the centroids are different points of the object: then the
// middle of the part both eyes see, measured from the side whose surroundings look alike in the
// two images (the face's own silhouette; beyond a cut lies the occluder in one eye only).
std::array<cv::Point2d, 2> correspondingBlobPoints(const std::array<Blob, 2>& blobs,
                                                   double tolerance_px = 1.5,
                                                   double tolerance_share = 0.12);

// Whether two blobs look like the same face: areas within a factor and mean colours close.
bool blobsAgree(const Blob& a, const Blob& b, double max_area_ratio = 1.6,
                double max_color_distance = 30);

}  // namespace smart
