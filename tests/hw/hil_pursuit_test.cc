// Hardware-in-the-loop pursuit: the vergence controller pursues a generated moving ball through
// the real firmware in the simavr bench over its pty (its speed limits, its link, the wall
// clock), each scene rendered at the angles and clock the firmware reports. Issue 27's bars must
// hold within a factor of 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bench_process.h"
#include "eval/pursuit_eval.h"
#include "support/run_smart.h"

namespace smart {
namespace {

// Trial set 1's first sine (a plain ball, 0.2 Hz, 9.8 degrees at 0.77 m), 5 s of the firmware's
// clock: the sine's bars, twice the simulator's, held >= 90 %. The other trials through the bench
// are `smart eval pursuit --port` figures (docs/PURSUIT.md); their acquisition varies with the
// wall-clock loop's rate from run to run, too much for a test.
TEST(HilPursuit, ASlowSineThroughTheFirmwareMeetsTwiceTheSimulationBars) {
  test::BenchProcess bench({});
  const std::filesystem::path dir = test::makeTempDir("hil-pursuit");
  PursuitEvalOptions o;
  o.serial_port = bench.pty();
  const PursuitTrialSpec spec = pursuitTrials(1, 1).front();
  ASSERT_EQ(spec.kind, "sine_azimuth");
  ASSERT_EQ(spec.frequency_hz, 0.2);
  const std::filesystem::path file = writePursuitScene(dir, spec);
  const PursuitTrialResult r = runPursuitTrial(file, spec, "ball_target", 5.0, o);
  std::printf("through the bench: %s\n", r.json().dump().c_str());
  // The bench runs the firmware in real time: a host too loaded to run the loop at 20 frames a
  // second (a third of its speed when this test was written) measures the host, not pursuit.
  if (r.frames_per_wall_s < 20)
    GTEST_SKIP() << "the loop ran at " << r.frames_per_wall_s
                 << " frames per wall second, under the 20 a real-time pursuit needs";
  ASSERT_FALSE(std::isnan(r.acquire_s)) << "the ball is pursued through the firmware";
  EXPECT_LT(r.acquire_s, 2.0) << "from the trial's start, not the firmware's uptime";
  const auto failures = pursuitTrialFailures(r, PursuitBars::throughTheFirmware());
  EXPECT_TRUE(failures.empty()) << failures.front();
  EXPECT_GE(r.held_share, 0.9);
  EXPECT_EQ(r.losses, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart
