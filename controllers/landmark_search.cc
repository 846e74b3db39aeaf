#include "controllers/landmark_search.h"

namespace smart {

LandmarkSearch::LandmarkSearch(const SaliencyParams& saliency, const SearchParams& search,
                               const LandmarkParams& landmark, RegionModulator* topdown)
    : saliency_(saliency), params_(search), topdown_(topdown), selector_(landmark) {
  builders_.emplace_back(saliency);
  builders_.emplace_back(saliency);
}

void LandmarkSearch::attend(const std::array<cv::Mat, 2>& color, const HeadIor& ior,
                            const JointVector& q, const PinholeCamera& camera) {
  for (int e = 0; e < 2; ++e) {
    builders_[e].compute(color[e], maps_[e]);
    scans_[e].reset(maps_[e], saliency_.scan_path, topdown_);
    ior.inhibit(scans_[e], static_cast<Eye>(e), q, camera);
    regions_[e].regions.clear();
    for (int k = 0; k < params_.regions; ++k) {
      auto r = scans_[e].next();
      if (!r) break;
      regions_[e].regions.push_back(*r);
    }
  }
}

double LandmarkSearch::iorRadiusPx(const PinholeCamera& camera) const {
  return scans_[0].iorRadius() > 0 ? scans_[0].iorRadius() : camera.height / 6.0;
}

}  // namespace smart
