#include "stereo/fixed_pair.h"

#include <cmath>

#include "core/error.h"
#include "head/head_kinematics.h"
#include "saliency/scan_path.h"
#include "stereo/object_centre.h"

namespace smart {

FixedPairResult findFixedPairLandmarks(const cv::Mat& left, const cv::Mat& right,
                                       const FixedPairOptions& o, const SaliencyParams& saliency) {
  require(!left.empty() && !right.empty(), "stereo pair: an image is empty");
  require(left.size() == right.size(),
          "stereo pair: the images differ in size (" + std::to_string(left.cols) + "x" +
              std::to_string(left.rows) + " and " + std::to_string(right.cols) + "x" +
              std::to_string(right.rows) + ")");
  require(left.type() == CV_8UC3 && right.type() == CV_8UC3, "stereo pair: colour images expected");
  require(o.baseline_m > 0, "stereo pair: --baseline must be > 0 m");
  require(o.hfov_deg > 1 && o.hfov_deg < 179, "stereo pair: --hfov must be in (1, 179) degrees");
  require(o.landmarks >= 1, "stereo pair: --landmarks must be >= 1");
  require(o.landmark.epipolar_tolerance_px > 0,
          "stereo pair: --epipolar-tolerance must be > 0 px, got " +
              std::to_string(o.landmark.epipolar_tolerance_px));

  FixedPairResult out;
  out.camera = PinholeCamera::fromHorizontalFov(o.hfov_deg * M_PI / 180.0, left.cols, left.rows);
  // Parallel cameras: the head's kinematics at rest with the eyes baseline apart.
  HeadGeometry g;
  g.left_eye_offset.y() = 0.5 * o.baseline_m;
  g.right_eye_offset.y() = -0.5 * o.baseline_m;
  const HeadKinematics kinematics(g);
  const JointVector q = JointVector::Zero();

  const std::array<cv::Mat, 2> images = {left, right};
  std::array<ScanPath, 2> scans;
  for (int e = 0; e < 2; ++e) {
    SaliencyMapBuilder builder(saliency);
    builder.compute(images[e], out.maps[e]);
    scans[e].reset(out.maps[e], saliency.scan_path, nullptr);
  }
  // Every region of a round is a master candidate and a slave candidate: the images do not
  // change, so a region not tried now would never be.
  LandmarkParams lp = o.landmark;
  lp.master_regions = lp.slave_regions = o.search_regions;
  LandmarkSelector selector(lp);
  ObjectCentreFinder centres;
  for (int k = 0; k < o.max_selections && static_cast<int>(out.landmarks.size()) < o.landmarks;
       ++k) {
    // Each selection looks at the next regions of both scan paths (the previous ones are
    // inhibited: IOR), as the closed loop does after each fixation.
    std::array<EyeRegions, 2> regions;
    for (int e = 0; e < 2; ++e)
      for (int r = 0; r < o.search_regions; ++r) {
        auto region = scans[e].next();
        if (!region) break;
        regions[e].regions.push_back(*region);
      }
    if (regions[0].regions.empty() || regions[1].regions.empty()) break;
    LandmarkSelection s = selector.select(images, regions, kinematics, q, out.camera);
    out.rejected.insert(out.rejected.end(), s.rejected.begin(), s.rejected.end());
    if (!s.landmark) continue;
    FixedPairLandmark f;
    f.landmark = *s.landmark;
    // The salient spot sits on an edge as often as not: report the middle of its object (at the
    // same disparity), as the closed loop verges on it.
    const int mi = static_cast<int>(f.landmark.master), si = 1 - mi;
    const ObjectCentre c = centres.find(
        images[mi], images[si], f.landmark.position[mi], f.landmark.position[si],
        static_cast<int>(std::lround(o.object_window_ior_radii * scans[mi].iorRadius())));
    if (c.valid) {
      f.landmark.position[mi] = c.master;
      f.landmark.position[si] = c.slave;
      // Left then right, whichever eye is the master.
      f.landmark.point =
          triangulateLandmark(kinematics, q, out.camera, toContinuousPixel(f.landmark.position[0]),
                              toContinuousPixel(f.landmark.position[1]));
    }
    f.disparity_px = f.landmark.position[0].x - f.landmark.position[1].x;
    f.z_m = out.camera.fx * o.baseline_m / f.disparity_px;
    out.landmarks.push_back(f);
    for (int e = 0; e < 2; ++e) scans[e].inhibit(f.landmark.position[e], scans[e].iorRadius());
  }
  return out;
}

}  // namespace smart
