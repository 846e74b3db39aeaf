#include "stereo/landmark_selector.h"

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
      l.position[mi] = mb.centroid;
      l.position[si] = sb.centroid;
      l.ncc = 1.0 - distance / 255.0;
      l.saliency = m.saliency;
      best = l;
    }
  }
  return best;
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
    // The central half of the IOR region; a plain face grows it to the whole region so that the
    // silhouette is part of what is compared.
    cv::Mat templ;
    for (double f : {0.5, 0.75, 1.0}) {
      templ = fittedPatch(images[mi], {m.x, m.y},
                          std::max(4, static_cast<int>(std::lround(f * m.radius))), 4);
      if (templ.empty() || patchContrast(templ) >= params_.min_contrast) break;
    }
    RejectedCandidate rejected{master, m, "", -1};
    if (templ.empty()) {
      rejected.reason = "region too close to the image border to compare";
      out.rejected.push_back(rejected);
      continue;
    }
    std::optional<StereoLandmark> by_blob;
    if (patchContrast(templ) < params_.min_contrast) {
      by_blob = verifyByBlob(images, regions, master, m, n_slave, y_threshold);
      if (!by_blob) {
        rejected.reason = "region too flat to compare, and no matching plain face in the slave eye";
        out.rejected.push_back(rejected);
        continue;
      }
    }
    const int half = templ.cols / 2;
    StereoLandmark candidate;
    if (by_blob) {
      candidate = *by_blob;
    } else {
      TemplateMatch best;
      bool any_in_band = false;
      for (int j = 0; j < n_slave; ++j) {
        const AttendedRegion& s = regions[si].regions[j];
        if (std::abs(s.y - m.y) >= y_threshold) continue;
        any_in_band = true;
        // Compare the IOR regions: the master's central patch anywhere inside the slave's region.
        const int reach = std::max(2, static_cast<int>(std::lround(s.radius - half)));
        const TemplateMatch match =
            matchTemplateNear(images[si], templ, {s.x, s.y}, reach,
                              static_cast<int>(std::ceil(y_threshold)), scratch_);
        if (match.found && match.score > best.score) best = match;
      }
      if (!any_in_band) {
        rejected.reason = "no slave region within the y threshold";
        out.rejected.push_back(rejected);
        continue;
      }
      if (!best.found || best.score < params_.verify_min_ncc) {
        rejected.reason = "IOR regions differ (NCC below threshold)";
        rejected.best_ncc = best.score;
        out.rejected.push_back(rejected);
        continue;
      }
      if (best.score - best.second_score < params_.min_uniqueness) {
        rejected.reason = "ambiguous match (another place in the slave region fits as well)";
        rejected.best_ncc = best.score;
        out.rejected.push_back(rejected);
        continue;
      }
      // Left-right consistency: the slave's patch at the match must lead back to the master's.
      const cv::Mat back_templ = centeredPatch(images[si], best.center, half);
      const TemplateMatch back = back_templ.empty() ? TemplateMatch{}
                                                    : matchTemplateNear(images[mi], back_templ,
                                                                        {m.x, m.y}, 4, 4, scratch_);
      if (!back.found ||
          std::hypot(back.center.x - m.x, back.center.y - m.y) > params_.consistency_px) {
        rejected.reason = "left-right check failed (the match does not lead back)";
        rejected.best_ncc = best.score;
        out.rejected.push_back(rejected);
        continue;
      }
      candidate.master = master;
      candidate.master_region = m;
      candidate.position[mi] = {m.x, m.y};
      candidate.position[si] = best.center;
      candidate.ncc = best.score;
      candidate.saliency = m.saliency;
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
