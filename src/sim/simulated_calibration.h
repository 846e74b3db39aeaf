// Calibration in the simulator (smart calibrate --scene S --camera typical --views N [--head]):
// a chessboard rendered at random poses in front of the head through the simulated cameras, its
// corners found as in real images; for the head calibration, the board at known distances on
// the head's midline with the eyes verging on it. In: a scene, a camera model, a board. Out: the
// board views for calibrateStereo and calibrateHead.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "calibration/chessboard.h"
#include "calibration/head_calibration.h"
#include "calibration/stereo_calibration.h"
#include "camera/camera_model.h"

namespace smart {

struct SimulatedCalibrationOptions {
  std::filesystem::path scene;
  int width = 320, height = 240;
  double baseline_m = 0.12;
  CameraModelParams camera;
  ChessboardSpec board;
  int views = 20;  // board views in which both eyes found the board
  // The eyes verge on a point this far ahead for every stereo view (parallel eyes share too
  // little of their fields for a board near the head); the board is at 0.7-1.3 times it.
  double stereo_vergence_m = 0.55;
  uint64_t seed = 1;
  bool head = false;  // also the views of the head calibration
  std::vector<double> head_distances_m = {0.55, 0.75, 1.0, 1.4};
  std::filesystem::path image_dir;  // non-empty: every view's pair written there as PNGs
};

struct SimulatedCalibrationViews {
  BoardViews stereo;
  std::vector<HeadCalibrationView> head;
  HeadKinematics kinematics;  // the model's, as the head calibration takes it
  CameraPairTruth truth;      // what the views were rendered with, for the report only
};

// Throws SmartError when the scene cannot be loaded or the board is found in too few views
// (after 4 x views attempts).
SimulatedCalibrationViews renderCalibrationViews(
    const SimulatedCalibrationOptions& options,
    const std::function<void(int found, int wanted)>& progress = {});

}  // namespace smart
