// Hardware-in-the-loop closed loop: the vergence controller drives the real firmware in the
// simavr bench over its pty, the near_far scene rendered at the encoder angles the firmware
// reports. The vergence bars of the simulation backend must hold within a factor of 2.
#include <gtest/gtest.h>

#include <cstdio>

#include "bench_process.h"
#include "core/image_io.h"
#include "eval/vergence_eval.h"

namespace smart {
namespace {

TEST(HilVergence, ClosedLoopThroughTheFirmwareMeetsTwiceTheSimulationBars) {
  test::BenchProcess bench({});
  VergenceEvalOptions o;
  o.generated_scenes = 0;
  o.include_hand_made = false;
  o.extra_scenes = {projectDataDir() / "scenes" / "near_far.xml"};
  // Eight fixations of near_far's ten objects take in a card or more. The loop runs against the
  // wall clock (the bench paces the firmware at real time), so how many frames they take varies
  // with the machine's load: the budget is generous and the run stops at the eighth.
  o.fixations_per_scene = 8;
  o.max_frames_per_scene = 1500;
  o.plots = false;
  o.serial_port = bench.pty();
  const VergenceEvalResult r = evaluateVergence(o);
  const VergenceMetrics& m = r.metrics;
  std::printf(
      "through the bench: %d fixations in %d frames (%.1f frames/s wall); cards %d: "
      "vergence median %.3f p95 %.3f deg, depth median %.2f %%; same object %.0f %%; "
      "convergence median %.0f ms\n",
      m.fixations, m.frames, m.frames_per_wall_s, m.card_fixations, m.card_vergence_median_deg,
      m.card_vergence_p95_deg, 100 * m.card_depth_error_median, 100 * m.verified_same_object,
      m.convergence_median_ms);
  // Each fixation, so that a failing run says which landmark missed and how (the run is paced
  // by the wall clock and does not repeat exactly).
  for (const ScoredFixation& f : r.fixations) {
    const FixationEvent& e = f.record.event;
    if (!f.record.truth) continue;
    const FixationTruth& t = *f.record.truth;
    std::printf(
        "  #%d %-6s %-12s same %d  vergence %.3f deg  depth %.3f m (true %.3f)  "
        "%d frames, %.0f ms\n",
        e.index, f.kind.c_str(), t.object.empty() ? "-" : t.object.c_str(), f.same_object ? 1 : 0,
        t.vergence_error_deg, e.depth_m, t.depth_m, e.frames, 1000 * e.convergence_s);
  }
  ASSERT_GE(m.fixations, 3) << "the loop through the firmware should fixate";
  EXPECT_EQ(m.monocular_fixations, 0);
  ASSERT_GE(m.card_fixations, 1) << "near_far has five cards";
  EXPECT_LE(m.card_vergence_median_deg, 2 * 0.1);
  EXPECT_LE(m.card_vergence_p95_deg, 2 * 0.25);
  if (m.depth_fixations > 0) {
    EXPECT_LE(m.card_depth_error_median, 2 * 0.02);
  }
}

}  // namespace
}  // namespace smart
