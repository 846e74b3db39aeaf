#include "attention/scan_path_training.h"

#include <cmath>

#include "attention/preference_modulator.h"
#include "core/error.h"

namespace smart {

ClassSupervisor::ClassSupervisor(const std::vector<std::string>& prefer,
                                 const std::vector<std::string>& refuse)
    : prefer_(prefer.begin(), prefer.end()), refuse_(refuse.begin(), refuse.end()) {
  for (const std::string& c : prefer_)
    require(!refuse_.count(c), "class \"" + c + "\" is both preferred and refused");
}

Supervision ClassSupervisor::decide(const std::string& object_class) const {
  if (prefer_.count(object_class)) return Supervision::Prefer;
  if (refuse_.count(object_class)) return Supervision::Refuse;
  return Supervision::Ignore;
}

std::vector<SupervisedRegion> trainOnScanPath(const SaliencyMaps& maps,
                                              const ScanPathParams& params, int regions,
                                              const RegionSupervisor& supervise,
                                              PreferenceMemory& memory) {
  require(regions >= 1, "training: regions per image must be >= 1, got " + std::to_string(regions));
  // Bottom-up only: the supervisor judges what the static SM attends, as in Fig. 12 (a).
  ScanPath path(maps, params);
  FeaturePatch patch;
  PreferenceInput input;
  std::vector<SupervisedRegion> decisions;
  for (int k = 0; k < regions; ++k) {
    const std::optional<AttendedRegion> region = path.next();
    if (!region) break;
    path.patch(*region, patch);
    const Supervision s = supervise(*region, patch);
    preferenceInput(*region, patch, input);
    memory.train(asVector(input), s);
    decisions.push_back({*region, s});
  }
  return decisions;
}

void preferenceInputAt(const SaliencyMaps& maps, const ScanPathParams& params, cv::Point2d at,
                       PreferenceInput& out) {
  const ScanPath path(maps, params);
  AttendedRegion region;
  region.x = at.x;
  region.y = at.y;
  region.radius = path.iorRadius();
  const cv::Point corner(static_cast<int>(std::floor(at.x - region.radius)),
                         static_cast<int>(std::floor(at.y - region.radius)));
  const int side = static_cast<int>(std::ceil(2 * region.radius)) + 2;
  region.roi = cv::Rect(corner, cv::Size(side, side)) & cv::Rect(cv::Point(0, 0), maps.image_size);
  FeaturePatch patch;
  path.patch(region, patch);
  preferenceInput(region, patch, out);
}

Resonance trainRegionAt(const SaliencyMaps& maps, const ScanPathParams& params, cv::Point2d at,
                        Supervision decision, PreferenceMemory& memory) {
  PreferenceInput input;
  preferenceInputAt(maps, params, at, input);
  return memory.train(asVector(input), decision);
}

}  // namespace smart
