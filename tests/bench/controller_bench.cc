// The closed loop's cost per control frame on the simulated head: from the rest pose to the
// first two fixations on table_top (search, verge and verify frames in their usual mix), render
// and physics included (s_per_frame; smart run prints the per-stage split).
#include <benchmark/benchmark.h>

#include "controllers/vergence_controller.h"
#include "core/image_io.h"
#include "sim/sim_head.h"

namespace smart {
namespace {

void BM_ClosedLoopTableTop(benchmark::State& state) {
  SimHead head(SimHeadOptions{.scene = projectDataDir() / "scenes" / "table_top.xml"});
  VergenceController controller(head, HeadKinematics(head.mujoco().geometry()), VergenceParams{},
                                SaliencyParams{});
  int64_t frames = 0;
  for (auto _ : state) {
    head.setPose(JointVector::Zero());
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
BENCHMARK(BM_ClosedLoopTableTop)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

}  // namespace
}  // namespace smart
