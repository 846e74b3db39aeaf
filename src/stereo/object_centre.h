// ObjectCentre: where the middle of the object under a verified landmark is. The pixels whose
// colour agrees between the eyes at the landmark's disparity, and not at a few pixels more or
// less, belong to surfaces at that depth: the object's texture and silhouette, not the plain
// or farther background. Their centroid in a window around the landmark is the object's middle.
#pragma once

#include <opencv2/core.hpp>

namespace smart {

struct ObjectCentreParams {
  int max_difference = 18;       // agreement: max over channels of the 3x3 mean colour difference
  int min_contrast = 30;         // ...and a difference this large at disparity + or - shift_px
  int shift_px = 3;              // the other disparities compared with
  int min_pixels = 12;           // fewer specific pixels: no estimate
  double smooth_sigma_px = 1.5;  // the image is blurred this much before the silhouette is grown
  int fill_step = 10;  // colour step between neighbours within one silhouette, per channel
  // A grown region thinner than min_silhouette_side_px is the blurred band along an edge: with
  // resolve_edge_bands the silhouette is looked for up to band_search_px on either side of it
  // (the side whose outline is at the landmark's depth), and there is none when neither side
  // ends inside the window; without, the band is taken as the silhouette.
  bool resolve_edge_bands = false;
  int min_silhouette_side_px = 3;
  int band_search_px = 6;
  // The silhouette takes in the adjacent smooth regions that have an edge of their own at the
  // landmark's depth (an object of several colours; see mergeAdjacentSegments).
  bool merge_segments = true;
  int min_own_edge_pixels = 4;       // specific pixels on a region's outer edge, at least...
  double min_own_edge_share = 0.25;  // ...and this share of it
  double max_merge_ratio = 4;        // a region at most this many times the silhouette's area
  int merge_rounds = 4;
  int merge_reach_px = 4;  // a region within this of the silhouette is adjacent (blurred edges)
};

struct ObjectCentre {
  cv::Point2d master;    // centroid in the master image (pixel centres at integers)
  cv::Point2d slave;     // the same point in the slave image, at the landmark's disparity
  double radius_px = 0;  // farthest specific pixel from the centroid
  int pixels = 0;
  bool valid = false;
  bool filled = false;  // the middle is the grown silhouette's (else the specific pixels')
  bool landmark_on_silhouette = false;  // when filled: the landmark lies on it (within 2 px)
};

class ObjectCentreFinder {
 public:
  explicit ObjectCentreFinder(const ObjectCentreParams& params = {}) : params_(params) {}
  // master/slave: CV_8UC3 images; at_master/at_slave: the landmark in each (pixel centres at
  // integers); half_window: half side of the square searched around the landmark;
  // fill_half_window: of the square the silhouette is grown in (0: twice half_window).
  ObjectCentre find(const cv::Mat& master, const cv::Mat& slave, cv::Point2d at_master,
                    cv::Point2d at_slave, int half_window, int fill_half_window = 0);

 private:
  bool specificAtDisparity(cv::Point p, cv::Point disparity) const;
  double edgeSpecificShare(const cv::Rect& frect, cv::Point disparity, const cv::Rect& box) const;
  cv::Rect mergeAdjacentSegments(const cv::Rect& frect, cv::Point disparity, int fill_step,
                                 int area, cv::Rect box);
  ObjectCentreParams params_;
  cv::Mat mean_m_, mean_s_, diff_, d0_, dshift_, dshift2_, agree_, specific_, smooth_, fill_,
      side_fill_, grown_, master_mean_, slave_mean_, silhouette_, near_;
};

}  // namespace smart
