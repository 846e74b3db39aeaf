// The closed loop's cost per control frame on the simulated head: from the rest pose to the
// first two fixations on table_top (search, verge and verify frames in their usual mix), render
// and physics included (s_per_frame; smart run prints the per-stage split). Through the typical
// camera and its calibration (BM_ClosedLoopTableTopTypicalCalibrated): the wide render, the
// lens, blur, sensor and latency, and the undistortion, all per frame.
#include <benchmark/benchmark.h>

#include "backends/calibrated_head.h"
#include "calibration/calibration_file.h"
#include "controllers/vergence_controller.h"
#include "core/image_io.h"
#include "sim/sim_head.h"

namespace smart {
namespace {

void runTableTop(benchmark::State& state, HeadBackend& head, const HeadKinematics& kinematics) {
  VergenceController controller(head, kinematics, VergenceParams{}, SaliencyParams{});
  int64_t frames = 0;
  for (auto _ : state) {
    head.placeAt(JointVector::Zero());
    controller.reset();
    const int before = controller.summary().frames;
    controller.run(2, 120);
    frames += controller.summary().frames - before;
  }
  state.counters["frames"] = benchmark::Counter(static_cast<double>(frames));
  state.counters["s_per_frame"] = benchmark::Counter(
      static_cast<double>(frames), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}

void BM_ClosedLoopTableTop(benchmark::State& state) {
  SimHead head(SimHeadOptions{.scene = projectDataDir() / "scenes" / "table_top.xml"});
  runTableTop(state, head, HeadKinematics(head.mujoco().geometry()));
}
BENCHMARK(BM_ClosedLoopTableTop)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// The calibration the controller would be given: the simulated pair's true K, D, colours and
// offsets (smart calibrate recovers them within its bars; docs/CALIBRATION.md). The cost is the
// same whatever the values.
StereoCalibration calibrationOf(const CameraPairTruth& t) {
  StereoCalibration c;
  c.image_width = t.eye[0].lens.pinhole.width;
  c.image_height = t.eye[0].lens.pinhole.height;
  c.K_left = t.eye[0].lens.opencvK();
  c.K_right = t.eye[1].lens.opencvK();
  c.D_left = t.eye[0].lens.opencvD();
  c.D_right = t.eye[1].lens.opencvD();
  c.R = cv::Matx33d::eye();
  c.T = cv::Vec3d(-0.12, 0, 0);
  c.right_gain = cv::Vec3d(0.95, 0.95, 0.95);
  c.has_head = true;
  for (int e = 0; e < 2; ++e) {
    c.zero_offset_deg[e] = t.eye[e].zero_offset_rad * 180 / M_PI;
    c.pitch_offset_deg[e] = t.eye[e].pitch_offset_rad * 180 / M_PI;
  }
  return c;
}

void BM_ClosedLoopTableTopTypicalCalibrated(benchmark::State& state) {
  auto sim = std::make_unique<SimHead>(SimHeadOptions{
      .scene = projectDataDir() / "scenes" / "table_top.xml", .camera = cameraPreset("typical")});
  const HeadKinematics kinematics(sim->mujoco().geometry());
  const StereoCalibration c = calibrationOf(*sim->cameras().truth());
  CalibratedHead head(std::move(sim), c, c.image_width, c.image_height);
  runTableTop(state, head, kinematics);
}
BENCHMARK(BM_ClosedLoopTableTopTypicalCalibrated)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0)
    ->UseRealTime();

}  // namespace
}  // namespace smart
