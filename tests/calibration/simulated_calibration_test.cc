// Calibration on rendered boards, the bars: through the typical camera, the stereo
// calibration recovers each eye's fx, fy within 0.5 %, cx, cy within 1 px, the baseline within
// 1 % at an RMS of at most 0.3 px, and the head calibration the zero offsets and pitch offsets
// within 0.05 degree, and the right camera's colours relative to the left's within 1 %. From the
// board's images alone: the truth is only compared with.
#include "sim/simulated_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "support/scene_files.h"

namespace smart {
namespace {

constexpr double kDeg = 180.0 / M_PI;

std::filesystem::path tableTop() {
  return std::filesystem::path(SMART_SOURCE_DIR) / "scenes" / "table_top.xml";
}

TEST(SimulatedCalibration, TheTypicalCamerasAreRecoveredWithinTheBars) {
  SimulatedCalibrationOptions o;
  o.scene = tableTop();
  o.camera = cameraPreset("typical");
  o.board = ChessboardSpec::parse("9x6", 0.025);
  o.views = 40;
  o.head = true;
  const SimulatedCalibrationViews v = renderCalibrationViews(o);
  ASSERT_EQ(v.stereo.left.size(), 40u);
  StereoCalibration c = calibrateStereo(v.stereo, o.board, StereoCalibrationOptions{});
  EXPECT_LE(c.rms_px, 0.3);
  for (int e = 0; e < 2; ++e) {
    const cv::Matx33d& k = e == 0 ? c.K_left : c.K_right;
    const cv::Matx33d truth = v.truth.eye[e].lens.opencvK();
    EXPECT_NEAR(k(0, 0) / truth(0, 0), 1.0, 0.005) << "fx, eye " << e;
    EXPECT_NEAR(k(1, 1) / truth(1, 1), 1.0, 0.005) << "fy, eye " << e;
    EXPECT_NEAR(k(0, 2), truth(0, 2), 1.0) << "cx, eye " << e;
    EXPECT_NEAR(k(1, 2), truth(1, 2), 1.0) << "cy, eye " << e;
  }
  EXPECT_NEAR(c.baseline() / o.baseline_m, 1.0, 0.01);
  // The right camera's colours to the left's: the ratio of the two eyes' exposure and white
  // balance, from the board's squares.
  for (int ch = 0; ch < 3; ++ch) {
    const SensorParams& l = v.truth.eye[0].sensor;
    const SensorParams& r = v.truth.eye[1].sensor;
    const double ratio =
        (l.exposure_gain * l.white_balance_bgr[ch]) / (r.exposure_gain * r.white_balance_bgr[ch]);
    EXPECT_NEAR(c.right_gain[ch] / ratio, 1.0, 0.01) << "channel " << ch;
    EXPECT_NEAR(c.right_offset[ch], 0.0, 2.0) << "channel " << ch;
  }

  ASSERT_GE(v.head.size(), 3u);
  const HeadCalibrationResult h = calibrateHead(c, v.kinematics, o.board, v.head);
  for (int e = 0; e < 2; ++e) {
    EXPECT_NEAR(h.zero_offset_deg[e], kDeg * v.truth.eye[e].zero_offset_rad, 0.05) << e;
    EXPECT_NEAR(h.pitch_offset_deg[e], kDeg * v.truth.eye[e].pitch_offset_rad, 0.05) << e;
  }
  // The offsets are really there to be found: the draw is not all zeros.
  EXPECT_GT(std::abs(v.truth.eye[1].zero_offset_rad) + std::abs(v.truth.eye[1].pitch_offset_rad),
            0.05 / kDeg);
}

TEST(SimulatedCalibration, TheHeadCalibrationNeedsTwoViews) {
  StereoCalibration c;
  const ChessboardSpec board = ChessboardSpec::parse("9x6", 0.025);
  try {
    calibrateHead(c, HeadKinematics{}, board, {});
    FAIL() << "no views accepted";
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace smart
