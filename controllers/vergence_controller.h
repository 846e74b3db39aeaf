// VergenceController: the closed loop of paper sections 2.4 and 3 on any HeadBackend, one control
// frame at a time, as a small state machine over the units of controllers/:
//   search (LandmarkSearch; NeckPolicy may make it wait or turn the head when it stalls)
//   -> verge (the landmark tracked in both eyes, vergenceTargets, ObjectAim, ConvergenceMonitor)
//   -> verify (FixationAcceptance on the converged point; the aim may move once)
//   -> fixated (depth by triangulation, HeadIor masks the converged region) -> search;
//   a landmark that moves (TargetFilter) is acquired on the move and pursued until it stops or
//   is lost (docs/PURSUIT.md), then the search goes on.
// A landmark given up at any step is masked for a while (HeadIor) and the search goes on.
#pragma once

#include <memory>

#include "controllers/vergence_events.h"
#include "controllers/vergence_params.h"
#include "head/head_backend.h"
#include "head/head_kinematics.h"
#include "saliency/saliency_params.h"
#include "saliency/scan_path.h"

namespace smart {

class VergenceController {
 public:
  // topdown may be null (bottom-up only); it is not owned. kinematics describe the head the
  // backend drives. Throws SmartError for parameters out of range.
  VergenceController(HeadBackend& head, const HeadKinematics& kinematics,
                     const VergenceParams& params, const SaliencyParams& saliency,
                     RegionModulator* topdown = nullptr);
  ~VergenceController();

  // Runs until `fixations` fixations are made or max_frames control frames have passed.
  RunSummary run(int fixations, int max_frames, VergenceObserver* observer = nullptr);
  // Runs `seconds` of the backend's time (whole control frames, at most seconds / period of them:
  // fewer when the backend's frames take longer), whatever the fixations: what is fixated and
  // moves is pursued, then the search goes on.
  RunSummary runFor(double seconds, VergenceObserver* observer = nullptr);
  // One control frame, the unit run() repeats: for viewers that pace, pause and single-step the
  // loop themselves.
  void step(VergenceObserver* observer = nullptr);
  // Counts and median stage times of every frame so far.
  RunSummary summary() const;
  // Back to searching with a fresh IOR: the landmark and every inhibited place are forgotten
  // (counts and frame numbers go on). The head's pose is the caller's (HeadBackend::placeAt).
  void reset();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace smart
