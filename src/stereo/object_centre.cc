#include "stereo/object_centre.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace smart {
namespace {

// Max over the three channels of |a - b|, per pixel (CV_8UC3 in, CV_8UC1 out).
void channelMaxAbsDiff(const cv::Mat& a, const cv::Mat& b, cv::Mat& diff, cv::Mat& out) {
  cv::absdiff(a, b, diff);
  out.create(diff.size(), CV_8UC1);
  for (int y = 0; y < diff.rows; ++y) {
    const cv::Vec3b* d = diff.ptr<cv::Vec3b>(y);
    uint8_t* o = out.ptr<uint8_t>(y);
    for (int x = 0; x < diff.cols; ++x) o[x] = std::max({d[x][0], d[x][1], d[x][2]});
  }
}

// Whether no 4-neighbour of p is within `step` of it in every channel: a flood fill from p (the
// floating range) would take p alone.
bool isolatedPixel(const cv::Mat& image, cv::Point p, int step) {
  const cv::Vec3b c = image.at<cv::Vec3b>(p);
  const cv::Point neighbours[4] = {{p.x - 1, p.y}, {p.x + 1, p.y}, {p.x, p.y - 1}, {p.x, p.y + 1}};
  for (const cv::Point& q : neighbours) {
    if (q.x < 0 || q.y < 0 || q.x >= image.cols || q.y >= image.rows) continue;
    const cv::Vec3b v = image.at<cv::Vec3b>(q);
    if (std::abs(c[0] - v[0]) <= step && std::abs(c[1] - v[1]) <= step &&
        std::abs(c[2] - v[2]) <= step)
      return false;
  }
  return true;
}

// Whether a region's bounding box (from floodFill) stays off the edge of its window.
bool endsInside(const cv::Rect& box, cv::Size window) {
  return box.x > 0 && box.y > 0 && box.x + box.width < window.width &&
         box.y + box.height < window.height;
}

}  // namespace

// Specific at the landmark's disparity, for a master pixel p (image coordinates), on the whole
// images' 3x3 means (the test of the specific pixels).
bool ObjectCentreFinder::specificAtDisparity(cv::Point p, cv::Point disparity) const {
  const int s = params_.shift_px;
  const cv::Point q = p + disparity;
  if (q.x < s || q.y < 0 || q.x >= slave_mean_.cols - s || q.y >= slave_mean_.rows) return false;
  const cv::Vec3b m = master_mean_.at<cv::Vec3b>(p);
  const auto maxDiff = [&](cv::Point at) {
    const cv::Vec3b v = slave_mean_.at<cv::Vec3b>(at);
    return std::max({std::abs(m[0] - v[0]), std::abs(m[1] - v[1]), std::abs(m[2] - v[2])});
  };
  return maxDiff(q) <= params_.max_difference &&
         std::max(maxDiff(q - cv::Point(s, 0)), maxDiff(q + cv::Point(s, 0))) >=
             params_.min_contrast;
}

// The share of the grown silhouette's (fill_, 255) outer edge that is specific at the landmark's
// disparity: high all round an object, low on a stretch of background bounded by its texture.
double ObjectCentreFinder::edgeSpecificShare(const cv::Rect& frect, cv::Point disparity,
                                             const cv::Rect& box) const {
  int edge = 0, specific = 0;
  for (int y = box.y + 1; y < box.y + 1 + box.height; ++y) {
    const uint8_t* row = fill_.ptr<uint8_t>(y);
    for (int x = box.x + 1; x < box.x + 1 + box.width; ++x) {
      if (row[x] != 255) continue;
      if (row[x - 1] == 255 && row[x + 1] == 255 && fill_.at<uint8_t>(y - 1, x) == 255 &&
          fill_.at<uint8_t>(y + 1, x) == 255)
        continue;
      ++edge;
      specific += specificAtDisparity(frect.tl() + cv::Point(x - 1, y - 1), disparity);
    }
  }
  return edge > 0 ? static_cast<double>(specific) / edge : 0.0;
}

// An object of several colours (a ball with a cap of another colour, a checkered card, a box's
// faces in different light) is several smooth regions: the first grown silhouette is one of them.
// A region of the blurred image that comes within merge_reach_px of the silhouette, ends inside the
// window and is at most max_merge_ratio times its area joins it when the region's outer edge (its
// boundary farther than that from the silhouette) lies at the landmark's depth: enough of its
// pixels are disparity-specific at the landmark's disparity (the same test as the specific
// pixels'). A stretch of wall beside the object ends at edges of the wall's depth, and stays out.
// master_mean / slave_mean: the whole images' 3x3 means; disparity: slave minus master position.
// Returns the grown silhouette's bounding box (box: the first region's, frect coordinates).
cv::Rect ObjectCentreFinder::mergeAdjacentSegments(const cv::Rect& frect, cv::Point disparity,
                                                   int fill_step, int area, cv::Rect box) {
  const int reach = params_.merge_reach_px;
  const auto specificAt = [&](cv::Point p) { return specificAtDisparity(p, disparity); };
  // grown_: 255 the silhouette, 2..254 candidate regions of this round, 0 the rest.
  fill_.copyTo(grown_);
  const cv::Scalar step = cv::Scalar::all(fill_step);
  const cv::Rect interior(1, 1, frect.width, frect.height);
  // near_: within `reach` (Chebyshev) of the silhouette, updated after every merge.
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {2 * reach + 1, 2 * reach + 1});
  const auto updateNear = [&] {
    cv::compare(grown_, 255, silhouette_, cv::CMP_EQ);
    cv::dilate(silhouette_, near_, kernel);
  };
  const auto near255 = [&](cv::Point g) { return interior.contains(g) && near_.at<uint8_t>(g); };
  updateNear();
  for (int round = 0; round < params_.merge_rounds; ++round) {
    // The regions within reach of the silhouette, each grown from its first such pixel.
    struct Segment {
      int label, area;
      cv::Rect box;  // frect coordinates
    };
    std::vector<Segment> segments;
    int next_label = 2;  // floodFill sets the mask's border to 1
    const cv::Rect ring = cv::Rect(box.x + 1 - reach, box.y + 1 - reach, box.width + 2 * reach,
                                   box.height + 2 * reach) &
                          interior;
    for (int y = ring.y; y < ring.y + ring.height && next_label < 255; ++y)
      for (int x = ring.x; x < ring.x + ring.width && next_label < 255; ++x) {
        const cv::Point g(x, y);
        if (grown_.at<uint8_t>(g) || !near255(g)) continue;
        if (isolatedPixel(smooth_, g - cv::Point(1, 1), fill_step)) {
          grown_.at<uint8_t>(g) = 1;  // a one-pixel region (a blurred edge): no flood needed
          continue;
        }
        cv::Rect seg_box;
        const int label = next_label;
        const int seg_area =
            cv::floodFill(smooth_, grown_, g - cv::Point(1, 1), cv::Scalar(), &seg_box, step, step,
                          4 | cv::FLOODFILL_MASK_ONLY | (label << 8));
        if (endsInside(seg_box, frect.size()) && seg_area >= params_.min_pixels &&
            seg_area <= params_.max_merge_ratio * area) {
          segments.push_back({label, seg_area, seg_box});
          ++next_label;
        } else {
          // Not a candidate (the blurred band along an edge, the background): marked visited
          // (1), its label free again.
          cv::Mat roi = grown_(seg_box + cv::Point(1, 1));
          roi.setTo(1, roi == label);
        }
      }
    bool merged = false;
    for (const Segment& seg : segments) {
      int edge = 0, specific = 0;
      for (int y = seg.box.y + 1; y < seg.box.y + 1 + seg.box.height; ++y) {
        const uint8_t* row = grown_.ptr<uint8_t>(y);
        for (int x = seg.box.x + 1; x < seg.box.x + 1 + seg.box.width; ++x) {
          if (row[x] != seg.label) continue;
          const uint8_t n[4] = {row[x - 1], row[x + 1], grown_.at<uint8_t>(y - 1, x),
                                grown_.at<uint8_t>(y + 1, x)};
          bool outer = false;
          for (const uint8_t v : n) outer |= v != seg.label && v != 255;
          if (!outer || near255({x, y})) continue;
          ++edge;
          specific += specificAt(frect.tl() + cv::Point(x - 1, y - 1));
        }
      }
      if (specific < params_.min_own_edge_pixels || specific < params_.min_own_edge_share * edge)
        continue;
      cv::Mat roi = grown_(seg.box + cv::Point(1, 1));
      roi.setTo(255, roi == seg.label);
      area += seg.area;
      box |= seg.box;
      merged = true;
      updateNear();
    }
    if (!merged) break;
    // Candidates that did not join, and the rest, are unvisited again for the next round
    // (floodFill sets the border again).
    grown_.setTo(0, ~silhouette_);
  }
  cv::compare(grown_, 255, fill_, cv::CMP_EQ);
  return box;
}

ObjectCentre ObjectCentreFinder::find(const cv::Mat& master, const cv::Mat& slave,
                                      cv::Point2d at_master, cv::Point2d at_slave, int half_window,
                                      int fill_half_window) {
  ObjectCentre out;
  const int s = params_.shift_px;
  const cv::Point cm(static_cast<int>(std::lround(at_master.x)),
                     static_cast<int>(std::lround(at_master.y)));
  const cv::Point cs(static_cast<int>(std::lround(at_slave.x)),
                     static_cast<int>(std::lround(at_slave.y)));
  // The largest window around both landmarks that fits in both images, the slave's with room
  // for the shifted comparisons.
  const int h = std::min({half_window, cm.x, cm.y, master.cols - 1 - cm.x, master.rows - 1 - cm.y,
                          cs.x - s, cs.y, slave.cols - 1 - cs.x - s, slave.rows - 1 - cs.y});
  if (h < 4) return out;
  const int side = 2 * h + 1;
  cv::blur(master(cv::Rect(cm.x - h, cm.y - h, side, side)), mean_m_, {3, 3});
  cv::blur(slave(cv::Rect(cs.x - h - s, cs.y - h, side + 2 * s, side)), mean_s_, {3, 3});
  channelMaxAbsDiff(mean_m_, mean_s_(cv::Rect(s, 0, side, side)), diff_, d0_);
  // Disparity-specific: agrees at the landmark's disparity and differs at one of the neighbouring
  // disparities at least (a plain area agrees at all of them; an edge differs on one side).
  channelMaxAbsDiff(mean_m_, mean_s_(cv::Rect(0, 0, side, side)), diff_, dshift_);
  channelMaxAbsDiff(mean_m_, mean_s_(cv::Rect(2 * s, 0, side, side)), diff_, dshift2_);
  cv::max(dshift_, dshift2_, dshift_);
  cv::compare(d0_, params_.max_difference, agree_, cv::CMP_LE);
  cv::compare(dshift_, params_.min_contrast, specific_, cv::CMP_GE);
  cv::bitwise_and(agree_, specific_, specific_);
  // All of them in the window: an object's texture may not agree between the eyes (texels
  // finer than a pixel alias differently in each eye), which leaves its edges unconnected.
  double sx = 0, sy = 0;
  int count = 0;
  for (int y = 0; y < side; ++y) {
    const uint8_t* sp = specific_.ptr<uint8_t>(y);
    for (int x = 0; x < side; ++x)
      if (sp[x]) sx += x, sy += y, ++count;
  }
  if (count < params_.min_pixels) return out;
  double mx = sx / count, my = sy / count;
  double r2 = 0;
  for (int y = 0; y < side; ++y) {
    const uint8_t* sp = specific_.ptr<uint8_t>(y);
    for (int x = 0; x < side; ++x)
      if (sp[x]) r2 = std::max(r2, (x - mx) * (x - mx) + (y - my) * (y - my));
  }
  // That centroid lies inside the object but is pulled by how unevenly the specific pixels
  // cover it (shading, texture density), by other objects in the window and by the window's
  // edge when the object is larger. The object's silhouette is the smoothly coloured region
  // around it that ends at the colour edge against the background: grown from the centroid over
  // the blurred image (which averages out texels finer than a pixel) in a larger window
  // (fill_half_window, by default twice the first; cut by the image). When it ends inside that
  // window, its centroid is the middle.
  const cv::Point seed(cm.x - h + static_cast<int>(std::lround(mx)),
                       cm.y - h + static_cast<int>(std::lround(my)));
  const int fh = fill_half_window > 0 ? fill_half_window : 2 * half_window;
  const cv::Rect frect = cv::Rect(seed.x - fh, seed.y - fh, 2 * fh + 1, 2 * fh + 1) &
                         cv::Rect(0, 0, master.cols, master.rows);
  if (frect.width >= 9 && frect.height >= 9) {
    const cv::Point local = seed - frect.tl();
    cv::GaussianBlur(master(frect), smooth_, {0, 0}, params_.smooth_sigma_px);
    // The colour step allowed between neighbours: the largest that keeps the region inside the
    // window. A soft or low-contrast stretch of the silhouette lets a generous step leak into
    // the background; a small one breaks a textured object into pieces.
    cv::Rect box;
    int area = 0, step_used = params_.fill_step;
    // A region thinner than min_silhouette_side_px is the blurred band along an edge (its
    // pixels differ little along the edge and much across it), not an object (with
    // resolve_edge_bands); `band` keeps the first such region.
    const auto grow = [&](cv::Point from, cv::Rect* band) {
      for (const int fill_step :
           {params_.fill_step, params_.fill_step * 2 / 3, params_.fill_step / 2}) {
        fill_.create(frect.height + 2, frect.width + 2, CV_8UC1);
        fill_.setTo(0);
        const cv::Scalar step = cv::Scalar::all(fill_step);
        area = cv::floodFill(smooth_, fill_, from, cv::Scalar(), &box, step, step,
                             4 | cv::FLOODFILL_MASK_ONLY | (255 << 8));
        step_used = fill_step;
        if (!endsInside(box, frect.size())) continue;
        if (!params_.resolve_edge_bands ||
            std::min(box.width, box.height) >= params_.min_silhouette_side_px)
          return true;
        if (band && band->area() == 0) *band = box;
      }
      return false;
    };
    cv::Rect band;
    bool bounded = grow(local, &band);
    // The whole images' 3x3 means (specificAtDisparity), computed once, when first needed.
    bool means_ready = false;
    const auto wholeImageMeans = [&] {
      if (means_ready) return;
      cv::blur(master, master_mean_, {3, 3});
      cv::blur(slave, slave_mean_, {3, 3});
      means_ready = true;
    };
    if (!bounded && band.area() > 0) {
      // The seed lay on an edge's band: the silhouette is the region on one side of it, the one
      // whose outer edge is at the landmark's depth rather than the background beside it.
      wholeImageMeans();
      // Each side is walked outwards from the band past the edge's blur (a thin region again)
      // until a region grows, or the fill leaks there.
      const bool vertical = band.width < band.height;
      const cv::Rect inside(0, 0, frect.width, frect.height);
      double best_share = -1;
      cv::Rect best_box;
      int best_area = 0, best_step = step_used;
      for (const int dir : {-1, 1}) {
        for (int d = 2; d <= params_.band_search_px; ++d) {
          const cv::Point side =
              vertical ? cv::Point(dir < 0 ? band.x - d : band.x + band.width - 1 + d, local.y)
                       : cv::Point(local.x, dir < 0 ? band.y - d : band.y + band.height - 1 + d);
          if (!inside.contains(side)) break;
          cv::Rect thin;
          if (!grow(side, &thin)) {
            if (thin.area() == 0) break;  // leaked: the background's side
            continue;
          }
          const double share = edgeSpecificShare(frect, cs - cm, box);
          if (share > best_share) {
            best_share = share;
            fill_.copyTo(side_fill_);
            best_box = box, best_area = area, best_step = step_used;
          }
          break;
        }
      }
      if (best_share >= 0) {
        side_fill_.copyTo(fill_);
        box = best_box, area = best_area, step_used = best_step;
        bounded = true;
      }
    }
    if (bounded && area >= params_.min_pixels && params_.merge_segments) {
      wholeImageMeans();
      box = mergeAdjacentSegments(frect, cs - cm, step_used, area, box);
    }
    if (bounded && area >= params_.min_pixels) {
      const cv::Moments m = cv::moments(fill_(cv::Rect(1, 1, frect.width, frect.height)), true);
      const double fx = m.m10 / m.m00, fy = m.m01 / m.m00;
      double fill_r2 = 0;
      for (int y = box.y; y < box.y + box.height; ++y) {
        const uint8_t* fp = fill_.ptr<uint8_t>(y + 1) + 1;
        for (int x = box.x; x < box.x + box.width; ++x)
          if (fp[x]) fill_r2 = std::max(fill_r2, (x - fx) * (x - fx) + (y - fy) * (y - fy));
      }
      // Back to the coordinates of the specific pixels' window; a silhouette whose middle lies
      // outside it is not the one around the landmark (a patch of background, another object).
      const double sx_w = frect.x + fx - (cm.x - h), sy_w = frect.y + fy - (cm.y - h);
      if (sx_w >= 0 && sy_w >= 0 && sx_w < side && sy_w < side) {
        mx = sx_w;
        my = sy_w;
        r2 = fill_r2;
        out.filled = true;
        // Whether the landmark itself is on the silhouette (or within 2 px of it).
        const cv::Point at(static_cast<int>(std::lround(at_master.x)) - frect.x + 1,
                           static_cast<int>(std::lround(at_master.y)) - frect.y + 1);
        const cv::Rect near =
            cv::Rect(at.x - 2, at.y - 2, 5, 5) & cv::Rect(0, 0, fill_.cols, fill_.rows);
        out.landmark_on_silhouette = near.area() > 0 && cv::countNonZero(fill_(near)) > 0;
      }
    }
  }
  const cv::Point2d offset(cm.x - h + mx - at_master.x, cm.y - h + my - at_master.y);
  out.master = at_master + offset;
  out.slave = at_slave + offset;
  out.radius_px = std::sqrt(r2);
  out.pixels = count;
  out.valid = true;
  return out;
}

}  // namespace smart
