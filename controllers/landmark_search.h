// LandmarkSearch: one search frame of the closed loop. The saliency map of each eye (paper
// section 2.2, with the top-down gains of section 2.3 when a memory is given), its IOR scan path
// masked where the head-frame IOR projects, the first regions of both, and the choice of a
// verified landmark: master by larger saliency, slave candidates in the y band, NCC verification,
// S*exp(-z/tau) (section 2.4, LandmarkSelector). In: both images, the joints, the IOR. Out: the
// selection (landmark or none, rejected candidates), the maps and regions for viewers.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "controllers/head_ior.h"
#include "controllers/vergence_params.h"
#include "saliency/motion_conspicuity.h"
#include "saliency/saliency_map_builder.h"
#include "saliency/scan_path.h"
#include "stereo/landmark_selector.h"

namespace smart {

class LandmarkSearch {
 public:
  // topdown may be null (bottom-up only); it is not owned.
  LandmarkSearch(const SaliencyParams& saliency, const SearchParams& search,
                 const LandmarkParams& landmark, RegionModulator* topdown);

  // With the motion map on (SaliencyParams::motion), every frame's images are kept with the
  // cameras' orientation at the joints q they were taken at, time in seconds; sharp: the gaze was
  // slow enough for unsmeared images. Without it, nothing is done.
  void observe(const std::array<cv::Mat, 2>& color, const HeadKinematics& kinematics,
               const JointVector& q, const PinholeCamera& camera, double time, bool sharp);
  // Forgets the frames observe() kept.
  void clearMotion();
  // The maps and scan paths of both eyes (CV_8UC3 images taken at joints q, the IOR projected
  // at q): the first SearchParams::regions regions of each. With the motion map on, SM has
  // weight * M added, M of the last frame observe() was given (these images); over the first
  // 2 baseline_s after the start or a reset M is zeros (nothing to compare with), and the
  // search does not wait for it.
  void attend(const std::array<cv::Mat, 2>& color, const HeadIor& ior, const JointVector& q,
              const PinholeCamera& camera);
  // The landmark chosen among the regions attend() found, or the reasons there is none.
  LandmarkSelection select(const std::array<cv::Mat, 2>& color, const HeadKinematics& kinematics,
                           const JointVector& q, const PinholeCamera& camera) {
    return selector_.select(color, regions_, kinematics, q, camera);
  }

  // Neither eye's scan path had a region left above the saliency floor.
  bool ranOut() const { return regions_[0].regions.empty() && regions_[1].regions.empty(); }
  // The scan path's IOR radius in image pixels; before the first search a sixth of the height.
  double iorRadiusPx(const PinholeCamera& camera) const;
  const std::array<SaliencyMaps, 2>& maps() const { return maps_; }
  const std::array<EyeRegions, 2>& regions() const { return regions_; }

 private:
  SaliencyParams saliency_;
  SearchParams params_;
  RegionModulator* topdown_;
  std::vector<SaliencyMapBuilder> builders_;  // one per eye (each keeps its own buffers)
  std::array<MotionConspicuity, 2> motion_;
  std::array<SaliencyMaps, 2> maps_;
  std::array<ScanPath, 2> scans_;
  std::array<EyeRegions, 2> regions_;
  LandmarkSelector selector_;
};

}  // namespace smart
