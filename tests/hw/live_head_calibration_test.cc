// The head calibration on a running head: the firmware in the simavr bench over its pty drives
// the eyes onto the board at each distance, the cameras (typical, rendered at the encoder angles
// the firmware reports) see it, and the offsets found are the camera model's mounting errors
// within issue 25's 0.05 degree. The stereo calibration comes from rendered boards, as
// `smart calibrate --scene` makes it.
#include "backends/live_head_calibration.h"

#include <gtest/gtest.h>

#include "backends/backend_factory.h"
#include "bench_process.h"
#include "calibration/stereo_calibration.h"
#include "core/error.h"
#include "core/image_io.h"
#include "sim/calibration_board.h"
#include "sim/simulated_calibration.h"

namespace smart {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

TEST(LiveHeadCalibration, ThroughTheFirmwareFindsTheCamerasMountingErrors) {
  const std::filesystem::path scene = projectDataDir() / "scenes" / "table_top.xml";
  SimulatedCalibrationOptions so;
  so.scene = scene;
  so.camera = cameraPreset("typical");
  so.views = 40;
  const SimulatedCalibrationViews rendered = renderCalibrationViews(so, {});
  const StereoCalibration stereo = calibrateStereo(rendered.stereo, so.board, {});

  test::BenchProcess bench({});
  const SceneWithBoard with_board(scene, boardGeometry(so.board));
  BackendOptions bo;
  bo.backend = "serial";
  bo.port = bench.pty();
  bo.cameras = "sim";
  bo.scene = with_board.file().string();
  bo.baseline = stereo.baseline();
  bo.camera = so.camera;
  Backend backend = makeBackend(bo);
  std::vector<std::string> lines;
  int prompts = 0;
  const HeadCalibrationResult h = calibrateHeadLive(
      backend, stereo, so.board, {},
      [&](int, int, double, const std::string&) { return ++prompts > 0; },
      [&](const std::string& line) { lines.push_back(line); });
  EXPECT_EQ(prompts, 0) << "in a rendered scene the program puts the board there";
  EXPECT_GE(h.views, 2);
  EXPECT_EQ(lines.size(), 4u) << "one line per distance";
  for (int e = 0; e < 2; ++e) {
    const auto& truth = rendered.truth.eye[e];
    ASSERT_GT(std::abs(truth.zero_offset_rad) + std::abs(truth.pitch_offset_rad), 1e-4)
        << "typical mounts the eyes with offsets";
    EXPECT_NEAR(h.zero_offset_deg[e], kDegPerRad * truth.zero_offset_rad, 0.05) << "eye " << e;
    EXPECT_NEAR(h.pitch_offset_deg[e], kDegPerRad * truth.pitch_offset_rad, 0.05) << "eye " << e;
  }
}

TEST(LiveHeadCalibration, APromptThatStopsWritesNothingAndSaysWhere) {
  // A head with no simulated world behind its cameras: a person places the board. They are
  // asked before the head moves, and stopping at the first view ends with nothing found.
  Backend backend;
  backend.world = nullptr;
  struct NoHead : HeadBackend {
    std::string name() const override { return "none"; }
    HeadState read() override { return {}; }
    void write(const JointVector&) override {}
    void grab(StereoFrame&) override {}
    void wait(double) override {}
    void stop() override {}
    void placeAt(const JointVector&) override { ADD_FAILURE() << "driven before the board"; }
    JointLimits limits() const override { return {}; }
    EncoderCalibration encoder() const override { return {}; }
    double baseline() const override { return 0.12; }
  };
  backend.head = std::make_unique<NoHead>();
  StereoCalibration c;
  c.image_width = 320;
  c.image_height = 240;
  try {
    calibrateHeadLive(
        backend, c, ChessboardSpec{}, {},
        [](int view, int, double, const std::string&) { return view < 1; },
        [](const std::string&) {});
    FAIL() << "expected SmartError";
  } catch (const SmartError& e) {
    EXPECT_STREQ(e.what(), "calibrate --head: stopped at view 1 of 4; nothing written");
  }
}

}  // namespace
}  // namespace smart
