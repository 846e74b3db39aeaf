// Pursuit (label `pursuit`): short closed-loop trials on moving targets that fail when the gaze
// error exceeds issue 27's bars, the generated motions' geometry, and the gain and phase fit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "core/atomic_file.h"
#include "core/image_io.h"
#include "eval/pursuit_eval.h"
#include "sim/mujoco_head.h"
#include "sim/scene_generator.h"
#include "support/run_smart.h"

namespace smart {
namespace {

TEST(PursuitScores, GainAndPhaseOfAKnownSine) {
  std::vector<double> t, x, y;
  for (int i = 0; i < 200; ++i) {
    const double s = i * 0.02, w = 2 * M_PI * 0.5;
    t.push_back(s);
    x.push_back(10 * std::sin(w * s) + 1);
    y.push_back(9.5 * std::sin(w * s - 4 * M_PI / 180) - 2);  // 0.95 of it, 4 deg behind
  }
  double gain = 0, lag = 0;
  gainAndPhase(t, x, y, 0.5, gain, lag);
  EXPECT_NEAR(gain, 0.95, 1e-9);
  EXPECT_NEAR(lag, 4, 1e-9);
}

// Frames every 0.1 s: the left eye 2 degrees off at 0.3 and 0.4 s (held again at 0.5), the
// right one 1.5 degrees off from 0.7 s to the last frame at 1.0. A walker that stays unheld
// longer than its bar fails, naming the stretch.
TEST(PursuitScores, TheLongestStretchNotHeldRunsToTheNextHeldFrameOrTheEnd) {
  std::vector<double> t, left, right;
  for (int i = 0; i <= 10; ++i) {
    t.push_back(0.1 * i);
    left.push_back(i == 3 || i == 4 ? 2.0 : 0.2);
    right.push_back(i >= 7 ? 1.5 : 0.3);
  }
  EXPECT_NEAR(longestUnheldS(t, left, right, 0), 0.3, 1e-9);
  EXPECT_NEAR(longestUnheldS(t, left, right, 0.8), 0.2, 1e-9) << "counted from 0.8 s";
  right.assign(right.size(), 0.3);
  EXPECT_NEAR(longestUnheldS(t, left, right, 0), 0.2, 1e-9);
  EXPECT_EQ(longestUnheldS(t, right, right, 0), 0) << "always held";

  PursuitTrialResult walk;
  walk.spec.kind = "walk";
  walk.acquire_s = 0.5;
  walk.scored_frames = 100;
  walk.held_share = 0.97;
  walk.rms_error_deg[0] = walk.rms_error_deg[1] = 0.3;
  walk.longest_unheld_s = 0.4;
  EXPECT_THAT(pursuitTrialFailures(walk), ::testing::IsEmpty());
  walk.longest_unheld_s = 0.62;
  EXPECT_THAT(pursuitTrialFailures(walk),
              ::testing::ElementsAre(::testing::HasSubstr("not held for 0.62 s")));
}

TEST(PursuitScenes, GeneratedTrialsMoveTheBallAsSpecified) {
  const std::filesystem::path dir = test::makeTempDir("pursuit-scenes");
  for (const PursuitTrialSpec& spec : pursuitTrials(1, 7)) {
    const std::filesystem::path file = writePursuitScene(dir, spec);
    MujocoHead head(file);
    ASSERT_EQ(head.motion().movers().size(), 1u) << spec.name;
    const KeyframePath& path = head.motion().movers()[0].path;
    const Eigen::Vector3d eyes(0.03, 0, 1.2);
    double lo = INFINITY, hi = 0, max_angle = 0, max_speed = 0;
    int samples = 0, at_speed = 0;
    for (double t = 0; t < 10; t += 0.01) {
      const Eigen::Vector3d d = path.position(t) - eyes;
      lo = std::min(lo, d.norm());
      hi = std::max(hi, d.norm());
      const double angle =
          spec.kind == "sine_elevation" ? std::atan2(d.z(), d.x()) : std::atan2(d.y(), d.x());
      max_angle = std::max(max_angle, std::abs(angle) * 180 / M_PI);
      max_speed = std::max(max_speed, path.velocity(t).norm());
      ++samples;
      at_speed += std::abs(path.velocity(t).norm() - 0.5) < 0.01;
    }
    if (spec.kind == "approach") {
      EXPECT_NEAR(lo, 0.5, 0.01) << spec.name;
      EXPECT_NEAR(hi, 2.5, 0.01) << spec.name;
      // At 0.5 m/s but for the smooth turns at the ends.
      EXPECT_GE(at_speed, 0.8 * samples) << spec.name;
      EXPECT_LT(max_speed, 0.7) << spec.name;
    } else {
      EXPECT_NEAR(lo, spec.distance_m, 1e-3) << spec.name;
      EXPECT_NEAR(max_angle, spec.amplitude_deg, 0.05) << spec.name;
      // The envelope: up to 15 degrees and 30 degree/s at the peak.
      EXPECT_LE(spec.amplitude_deg, 15);
      EXPECT_LE(2 * M_PI * spec.frequency_hz * spec.amplitude_deg, 30.0 + 1e-9) << spec.name;
    }
  }
  std::filesystem::remove_all(dir);
}

// Plain balls of trial set 1 on sines in azimuth at 0.2 and 1 Hz (0.77 and 2.32 m), 4 s each,
// and the hand-made pendulum at 0.5 Hz: every bar of a sine (RMS, maximum, gain; phase at
// 0.5 Hz). The trials that do not pass yet (docs/PURSUIT.md) are not here.
TEST(PursuitRegression, PlainBallsOnSinesArePursuedWithinTheBars) {
  const std::filesystem::path dir = test::makeTempDir("pursuit-trials");
  PursuitEvalOptions o;
  int ran = 0;
  for (const PursuitTrialSpec& spec : pursuitTrials(1, 1)) {
    if (spec.kind != "sine_azimuth" || spec.textured) continue;
    const std::filesystem::path file = writePursuitScene(dir, spec);
    const PursuitTrialResult r = runPursuitTrial(file, spec, "ball_target", 4.0, o);
    EXPECT_THAT(pursuitTrialFailures(r), ::testing::IsEmpty()) << r.json().dump();
    EXPECT_GE(r.held_share, 0.95) << spec.name;
    EXPECT_EQ(r.losses, 0) << spec.name;
    ++ran;
  }
  EXPECT_EQ(ran, 2);
  PursuitTrialSpec pendulum;
  pendulum.kind = "sine_azimuth";
  pendulum.frequency_hz = 0.5;
  const PursuitTrialResult r = runPursuitTrial(projectDataDir() / "scenes" / "pendulum_ball.xml",
                                               pendulum, "ball_swing", 4.0, o);
  EXPECT_THAT(pursuitTrialFailures(r), ::testing::IsEmpty()) << r.json().dump();
  std::filesystem::remove_all(dir);
}

TEST(PursuitRegression, WithoutPursuitTheSameBallIsNotHeld) {
  // The test above can fail: with pursuit off the landmark is verged on as a still one, and the
  // eyes fall off the swinging ball.
  PursuitEvalOptions o;
  o.params.pursuit.enabled = false;
  PursuitTrialSpec pendulum;
  pendulum.kind = "sine_azimuth";
  pendulum.frequency_hz = 0.5;
  const PursuitTrialResult r = runPursuitTrial(projectDataDir() / "scenes" / "pendulum_ball.xml",
                                               pendulum, "ball_swing", 4.0, o);
  EXPECT_THAT(pursuitTrialFailures(r), ::testing::Not(::testing::IsEmpty()));
}

// Trial set 1's approach and recede (0.5 m/s, 0.5-2.5 m), 6 s: fixated as a still ball, found
// receding by the watch, pursued in depth with its template matched at the ball's size: the
// approach bars (vergence RMS, depth RMS), held >= 90 %.
TEST(PursuitRegression, ABallApproachingAndRecedingMeetsTheDepthBars) {
  const std::filesystem::path dir = test::makeTempDir("pursuit-approach");
  const PursuitTrialSpec spec = pursuitTrials(1, 1).back();
  ASSERT_EQ(spec.kind, "approach");
  const std::filesystem::path file = writePursuitScene(dir, spec);
  const PursuitTrialResult r =
      runPursuitTrial(file, spec, "ball_target", 6.0, PursuitEvalOptions{});
  EXPECT_THAT(pursuitTrialFailures(r), ::testing::IsEmpty()) << r.json().dump();
  EXPECT_GE(r.held_share, 0.9);
  EXPECT_EQ(r.losses, 0);
  std::filesystem::remove_all(dir);
}

// A ball that stands still for 1.5 s and then recedes along the line of sight at 0.5 m/s: it is
// fixated as a still object, and the watch on it (FixationWatch) starts the pursuit once it
// moves. Without the watch it is never pursued: a verge's few frames do not show that motion.
TEST(PursuitRegression, AFixatedBallThatStartsToRecedeIsPursued) {
  const std::filesystem::path dir = test::makeTempDir("pursuit-late");
  PursuitTrialSpec spec = pursuitTrials(1, 1).back();
  ASSERT_EQ(spec.kind, "approach");
  const std::string xml =
      pursuitSceneXml(spec, headIncludePathFor(dir / "late.xml", headModelFile()));
  const std::regex data("trajectory:ball_target\" data=\"[^\"]*\"");
  const std::string late = std::regex_replace(
      xml, data,
      "trajectory:ball_target\" data=\"0 1.2 0.05 1.2; 1.5 1.2 0.05 1.2; 1.6 1.225 0.05 1.2; "
      "1.7 1.275 0.05 1.2; 3.5 2.175 0.05 1.2\"");
  ASSERT_NE(late, xml);
  writeTextAtomically(dir / "late.xml", late);
  PursuitEvalOptions o;
  const PursuitTrialResult watched = runPursuitTrial(dir / "late.xml", spec, "ball_target", 2.2, o);
  EXPECT_GE(watched.pursuits, 1) << watched.json().dump();
  EXPECT_GT(watched.acquire_s, 1.5);
  EXPECT_LT(watched.acquire_s, 2.0);
  o.params.pursuit.watch.watch_s = 0;
  const PursuitTrialResult unwatched =
      runPursuitTrial(dir / "late.xml", spec, "ball_target", 2.2, o);
  EXPECT_EQ(unwatched.pursuits, 0) << unwatched.json().dump();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart
