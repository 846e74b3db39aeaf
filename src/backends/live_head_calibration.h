// The head calibration on a running head (smart calibrate --head --calibration FILE): for each
// distance the board is put on the midline (moved by the program in a simulated scene, by a
// person on a real head when asked), the eyes are verged on it through the backend, the encoders
// read and the raw pair grabbed; calibrateHead turns the views into the eyes' offsets.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "backends/backend_factory.h"
#include "calibration/chessboard.h"
#include "calibration/head_calibration.h"
#include "calibration/stereo_calibration.h"

namespace smart {

struct LiveHeadCalibrationOptions {
  // From the point between the eyes to the board's centre, metres.
  std::vector<double> distances_m = {0.55, 0.75, 1.0, 1.4};
  double settle_s = 0.5;  // after the head reached the verged pose, before the pair is grabbed
  int attempts = 3;       // per distance, on a real head: the board not found, asked again
};

// Asks for the board at a distance (view: 1-based, of views) and waits until it is there;
// problem: why the last attempt at this distance failed ("" for the first). False: stop now.
using BoardPrompt =
    std::function<bool(int view, int views, double distance_m, const std::string& problem)>;
// Progress and what was skipped, one line each.
using CalibrationLog = std::function<void(const std::string& line)>;

// The backend must deliver raw images (made without a calibration file). In a simulated scene
// (backend.world) the scene must hold the board (writeSceneWithBoard), and prompt is not called.
// Throws SmartError when fewer than 2 distances give the board whole in both eyes, when the
// prompt says stop, or for a calibration of another image size.
HeadCalibrationResult calibrateHeadLive(Backend& backend, const StereoCalibration& calibration,
                                        const ChessboardSpec& board,
                                        const LiveHeadCalibrationOptions& options,
                                        const BoardPrompt& prompt, const CalibrationLog& log);

}  // namespace smart
