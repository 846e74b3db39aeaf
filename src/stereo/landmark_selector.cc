#include "stereo/landmark_selector.h"

#include <algorithm>
#include <cmath>

namespace smart {

std::optional<StereoLandmark> LandmarkSelector::verifyByBlob(
    const std::array<cv::Mat, 2>& images, const std::array<EyeRegions, 2>& regions, Eye master,
    const AttendedRegion& m, int n_slave, double y_threshold) {
  const int mi = static_cast<int>(master), si = 1 - mi;
  const Blob mb = blobs_.find(images[mi], {m.x, m.y});
  if (!mb.valid) return std::nullopt;
  std::optional<StereoLandmark> best;
  double best_distance = 1e9;
  for (int j = 0; j < n_slave; ++j) {
    const AttendedRegion& s = regions[si].regions[j];
    if (std::abs(s.y - m.y) >= y_threshold) continue;
    // The slave's peak may sit on the blob's rim: seed there, and failing that at the slave
    // peak moved by the master's peak-to-centroid offset.
    Blob sb = blobs_.find(images[si], {s.x, s.y});
    if (!blobsAgree(mb, sb))
      sb = blobs_.find(images[si], {s.x + mb.centroid.x - m.x, s.y + mb.centroid.y - m.y});
    if (!blobsAgree(mb, sb) || std::abs(sb.centroid.y - mb.centroid.y) >= y_threshold) continue;
    const cv::Scalar d = mb.mean_color - sb.mean_color;
    const double distance = std::sqrt(d.dot(d));
    if (distance < best_distance) {
      best_distance = distance;
      StereoLandmark l;
      l.master = master;
      l.master_region = m;
      std::array<Blob, 2> pair;
      pair[mi] = mb;
      pair[si] = sb;
      const std::array<cv::Point2d, 2> p = blobs_.pointsOf(pair);
      l.position[0] = p[0];
      l.position[1] = p[1];
      l.ncc = 1.0 - distance / 255.0;
      l.saliency = m.saliency;
      best = l;
    }
  }
  return best;
}

bool LandmarkSelector::verifyByTemplate(const std::array<cv::Mat, 2>& images,
                                        const std::array<EyeRegions, 2>& regions, Eye master,
                                        const AttendedRegion& m, const cv::Mat& templ, int n_slave,
                                        double y_threshold, const HeadKinematics& kinematics,
                                        const JointVector& q, const PinholeCamera& camera,
                                        StereoLandmark& candidate, RejectedCandidate& rejected,
                                        bool& ambiguous) {
  const int mi = static_cast<int>(master), si = 1 - mi;
  const int half = templ.cols / 2;
  const int y_reach = static_cast<int>(std::ceil(y_threshold));
  ambiguous = false;
  TemplateMatch best;
  bool any_in_band = false;
  for (int j = 0; j < n_slave; ++j) {
    const AttendedRegion& s = regions[si].regions[j];
    if (std::abs(s.y - m.y) >= y_threshold) continue;
    any_in_band = true;
    // Compare the IOR regions: the master's central patch anywhere inside the slave's region,
    // at rows within the y threshold of the master's (the threshold holds for the match, not
    // only for the regions' centres).
    const int reach = std::max(2, static_cast<int>(std::lround(s.radius - half)));
    const TemplateMatch match =
        matchTemplateNear(images[si], templ, {s.x, m.y}, reach, y_reach, scratch_);
    if (match.found && match.score > best.score) best = match;
  }
  rejected.best_ncc = best.score;
  if (!any_in_band) {
    rejected.reason = "no slave region within the y threshold";
    return false;
  }
  if (!best.found || best.score < params_.verify_min_ncc) {
    rejected.reason = "IOR regions differ (NCC below threshold)";
    return false;
  }
  if (best.score - best.second_score < params_.min_uniqueness) {
    rejected.reason = "ambiguous match (another place in the slave region fits as well)";
    ambiguous = true;
    return false;
  }
  // The epipolar check: along the slave's line of sight of the master's landmark, from the
  // nearest to the farthest plausible depth (the y band around it), the match must be the best
  // place and stand out. A slave region elsewhere on a textured background fits the patch
  // fairly well; the true correspondence, when it lies outside the slave's regions, fits better.
  const EpipolarSegment seg = epipolarSegment(kinematics, q, camera, master, {m.x, m.y},
                                              params_.min_depth_m, params_.max_depth_m);
  if (seg.valid) {
    const Eigen::Vector2d c = 0.5 * (seg.near_px + seg.far_px),
                          extent = (seg.near_px - seg.far_px).cwiseAbs();
    const cv::Point2d mid(c.x(), c.y());
    const int x_reach = static_cast<int>(std::ceil(extent.x() / 2)) + 2;
    const int y_reach_line = static_cast<int>(std::ceil(extent.y() / 2)) + y_reach;
    const TemplateMatch line =
        matchTemplateNear(images[si], templ, mid, x_reach, y_reach_line, scratch_);
    if (line.found &&
        std::hypot(line.center.x - best.center.x, line.center.y - best.center.y) >
            params_.consistency_px &&
        line.score > best.score) {
      rejected.reason = "a better match lies elsewhere on the epipolar line";
      rejected.best_ncc = line.score;
      return false;
    }
    if (line.found && line.score - line.second_score < params_.min_uniqueness) {
      rejected.reason = "ambiguous match along the epipolar line (repeating texture)";
      ambiguous = true;
      return false;
    }
    // A look-alike at another depth can fit as well as the true match (near_far's balls): the
    // y threshold admits it a few rows off the line, the geometry does not.
    const Eigen::Vector2d p(best.center.x, best.center.y), ab = seg.far_px - seg.near_px;
    const double t =
        std::clamp((p - seg.near_px).dot(ab) / std::max(ab.squaredNorm(), 1e-9), 0.0, 1.0);
    if ((seg.near_px + t * ab - p).norm() > params_.epipolar_tolerance_px) {
      rejected.reason = "the match lies off the epipolar line";
      rejected.best_ncc = best.score;
      return false;
    }
  }
  // Left-right consistency: the slave's patch at the match must lead back to the master's.
  const cv::Mat back_templ = centeredPatch(images[si], best.center, half);
  const TemplateMatch back =
      back_templ.empty() ? TemplateMatch{}
                         : matchTemplateNear(images[mi], back_templ, {m.x, m.y}, 4, 4, scratch_);
  if (!back.found ||
      std::hypot(back.center.x - m.x, back.center.y - m.y) > params_.consistency_px) {
    rejected.reason = "left-right check failed (the match does not lead back)";
    return false;
  }
  candidate.master = master;
  candidate.master_region = m;
  candidate.position[mi] = {m.x, m.y};
  candidate.position[si] = best.center;
  candidate.ncc = best.score;
  candidate.saliency = m.saliency;
  return true;
}

LandmarkSelection LandmarkSelector::select(const std::array<cv::Mat, 2>& images,
                                           const std::array<EyeRegions, 2>& regions,
                                           const HeadKinematics& kinematics, const JointVector& q,
                                           const PinholeCamera& camera) {
  LandmarkSelection out;
  // The eye whose dominant landmark is more salient is the master (section 3.1).
  const Eye master = regions[1].max_saliency() > regions[0].max_saliency() ? Eye::Right : Eye::Left;
  const Eye slave = master == Eye::Left ? Eye::Right : Eye::Left;
  const int mi = static_cast<int>(master), si = static_cast<int>(slave);
  const double y_threshold = params_.y_threshold_fraction * images[mi].rows;
  const int n_master = std::min<int>(params_.master_regions, regions[mi].regions.size());
  const int n_slave = std::min<int>(params_.slave_regions, regions[si].regions.size());

  for (int i = 0; i < n_master; ++i) {
    const AttendedRegion& m = regions[mi].regions[i];
    RejectedCandidate rejected{master, m, "", -1};
    StereoLandmark candidate;
    // The central half of the IOR region first; a plain face, or a texture that repeats, grows
    // it up to the whole region so that more of the object (its silhouette) is compared.
    bool verified = false, compared = false;
    for (double f : {0.5, 0.75, 1.0}) {
      const cv::Mat templ = fittedPatch(
          images[mi], {m.x, m.y}, std::max(4, static_cast<int>(std::lround(f * m.radius))), 4);
      if (templ.empty()) {
        if (!compared) rejected.reason = "region too close to the image border to compare";
        break;
      }
      if (patchContrast(templ) < params_.min_contrast) {
        if (f < 1.0) continue;
        const auto by_blob = verifyByBlob(images, regions, master, m, n_slave, y_threshold);
        if (by_blob) {
          candidate = *by_blob;
          verified = true;
        } else if (!compared) {
          rejected.reason =
              "region too flat to compare, and no matching plain face in the slave eye";
        }
        break;
      }
      compared = true;
      bool ambiguous = false;
      verified = verifyByTemplate(images, regions, master, m, templ, n_slave, y_threshold,
                                  kinematics, q, camera, candidate, rejected, ambiguous);
      if (verified) break;
      // Compared as a plain face, by its blob, where the patches settle nothing: an ambiguous
      // patch (a smoothly shaded ball fits its neighbourhood everywhere), or one that does not
      // correlate (on an object's rim half the patch is the background behind it, which moves
      // by another disparity).
      const bool uncorrelated =
          !ambiguous && rejected.best_ncc > -1 && rejected.best_ncc < params_.verify_min_ncc;
      if (!ambiguous && !uncorrelated) break;
      if (const auto by_blob = verifyByBlob(images, regions, master, m, n_slave, y_threshold)) {
        candidate = *by_blob;
        verified = true;
        break;
      }
      if (uncorrelated) break;  // a larger patch holds more of the same background
    }
    if (!verified) {
      out.rejected.push_back(rejected);
      continue;
    }
    candidate.point =
        triangulateLandmark(kinematics, q, camera, toContinuousPixel(candidate.position[0]),
                            toContinuousPixel(candidate.position[1]));
    if (!candidate.point.valid || candidate.point.depth_m < params_.min_depth_m ||
        candidate.point.depth_m > params_.max_depth_m) {
      rejected.reason = "lines of sight do not meet at a plausible depth";
      rejected.best_ncc = candidate.ncc;
      out.rejected.push_back(rejected);
      continue;
    }
    candidate.stereo_saliency = stereoSaliency(m.saliency, candidate.point.depth_m, params_.tau_m);
    if (!out.landmark || candidate.stereo_saliency > out.landmark->stereo_saliency)
      out.landmark = candidate;
  }
  return out;
}

}  // namespace smart
