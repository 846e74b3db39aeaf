// The closed loop's cost per control frame on the simulated head: from the rest pose to the
// first two fixations on table_top (search, verge and verify frames in their usual mix), render
// and physics included (s_per_frame; smart run prints the per-stage split). Through the typical
// camera and its calibration (BM_ClosedLoopTableTopTypicalCalibrated): the wide render, the
// lens, blur, sensor and latency, and the undistortion, all per frame.
#include <benchmark/benchmark.h>

#include "backends/calibrated_head.h"
#include "calibration/stereo_calibration.h"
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

void BM_ClosedLoopTableTopTypicalCalibrated(benchmark::State& state) {
  auto sim = std::make_unique<SimHead>(SimHeadOptions{
      .scene = projectDataDir() / "scenes" / "table_top.xml", .camera = cameraPreset("typical")});
  const HeadKinematics kinematics(sim->mujoco().geometry());
  // The calibration smart calibrate finds within its bars (docs/CALIBRATION.md); the cost per
  // frame is the same whatever its values.
  const StereoCalibration c = calibrationOfTruth(*sim->cameras().truth(), 0.12);
  CalibratedHead head(std::move(sim), c, c.image_width, c.image_height);
  runTableTop(state, head, kinematics);
}
BENCHMARK(BM_ClosedLoopTableTopTypicalCalibrated)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0)
    ->UseRealTime();

}  // namespace
}  // namespace smart
