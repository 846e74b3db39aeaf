// Training of the preference memory on the scan path (Fig. 12 (a)): each attended region of an
// image is shown to a supervisor, whose decision (prefer / refuse / nothing) trains the memory.
// Inputs: saliency maps, a supervisor, a memory. Output: the trained memory, the decisions.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "attention/preference_memory.h"
#include "attention/preference_modulator.h"
#include "saliency/scan_path.h"

namespace smart {

// The simulated supervisor: an object's class decides (the scene's own labels, objectClassAt in
// sim/ground_truth.h).
class ClassSupervisor {
 public:
  // Throws SmartError when a class is both preferred and refused.
  ClassSupervisor(const std::vector<std::string>& prefer, const std::vector<std::string>& refuse);
  Supervision decide(const std::string& object_class) const;

 private:
  std::set<std::string> prefer_, refuse_;
};

struct SupervisedRegion {
  AttendedRegion region;
  Supervision decision = Supervision::Ignore;
};

// Decides for one region of the scan path; the patch is the region's features and colour.
using RegionSupervisor = std::function<Supervision(const AttendedRegion&, const FeaturePatch&)>;

// Runs the bottom-up scan path over maps for up to regions steps, asks supervise for each region
// and trains memory with its patch. Returns the regions in scan order with the decisions.
std::vector<SupervisedRegion> trainOnScanPath(const SaliencyMaps& maps,
                                              const ScanPathParams& params, int regions,
                                              const RegionSupervisor& supervise,
                                              PreferenceMemory& memory);

// The memory's input for the disc of the scan path's IOR radius around `at` (image pixels) in
// maps' image: what trainRegionAt learns and what a memory is asked about a place.
void preferenceInputAt(const SaliencyMaps& maps, const ScanPathParams& params, cv::Point2d at,
                       PreferenceInput& out);

// Training on one region a person points at (the viewer's attended region: Fig. 12 (a) while the
// loop runs): the disc of the scan path's IOR radius around `at` (image pixels) in maps' image.
Resonance trainRegionAt(const SaliencyMaps& maps, const ScanPathParams& params, cv::Point2d at,
                        Supervision decision, PreferenceMemory& memory);

}  // namespace smart
