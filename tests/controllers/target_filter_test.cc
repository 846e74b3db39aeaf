// TargetFilter: the pursued target's state from noisy triangulated points: a still target is not
// taken for a moving one, a moving one is found moving within a few frames, and the prediction
// follows a sinusoid's phase.
#include "controllers/target_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace smart {
namespace {

constexpr double kDt = 0.02;
const Eigen::Vector3d kOrigin(0, 0, 0.08);

// A point at azimuth az (rad), range r, at the origin's height, with the measurement noise the
// filter assumes (direction 0.05 deg, range 0.7 % per m^2).
Eigen::Vector3d noisyPoint(double az, double el, double r, std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  const double dir = 0.05 * M_PI / 180;
  az += dir * n(rng);
  el += dir * n(rng);
  r += 0.007 * r * r * n(rng);
  return kOrigin + r * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                       std::sin(el));
}

TEST(TargetFilter, AStillTargetIsNeverTakenForAMovingOne) {
  std::mt19937 rng(3);
  int moving_frames = 0, frames = 0;
  for (int trial = 0; trial < 50; ++trial) {
    TargetFilter f;
    const double az = 0.3 * (trial % 7 - 3) / 3.0, r = 0.5 + 0.05 * trial;
    f.restart(noisyPoint(az, 0.05, r, rng), 0);
    for (int k = 1; k < 40; ++k) {
      f.update(noisyPoint(az, 0.05, r, rng), k * kDt);
      moving_frames += f.moving();
      ++frames;
    }
  }
  EXPECT_EQ(moving_frames, 0) << "of " << frames;
}

TEST(TargetFilter, PointsThatScatterMoreThanAssumedAreNotTakenForMotion) {
  // A still target far off the axes (FixationWatch) at 3 m whose range scatters three times
  // the assumed 0.7 % per m^2: judged against the assumed noise alone, its chance slopes read
  // as motion in depth; judged against the points' own scatter, they do not.
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 1);
  int moving_frames = 0, frames = 0;
  for (int trial = 0; trial < 50; ++trial) {
    TargetFilter f;
    auto point = [&] { return noisyPoint(0.2, 0.05, 3.0 + 3 * 0.007 * 9 * n(rng), rng); };
    f.restart(point(), 0);
    for (int k = 1; k < 40; ++k) {
      f.update(point(), k * kDt);
      moving_frames += f.moving();
      ++frames;
    }
  }
  EXPECT_EQ(moving_frames, 0) << "of " << frames;
}

TEST(TargetFilter, ATargetCrossingAt10DegPerSecondIsMovingWithinEightFrames) {
  std::mt19937 rng(5);
  const double rate = 10 * M_PI / 180;
  TargetFilter f;
  f.restart(noisyPoint(0, 0, 1.5, rng), 0);
  int first_moving = -1;
  for (int k = 1; k < 30 && first_moving < 0; ++k) {
    f.update(noisyPoint(rate * k * kDt, 0, 1.5, rng), k * kDt);
    if (f.moving()) first_moving = k;
  }
  ASSERT_GE(first_moving, 0);
  EXPECT_LE(first_moving, 8);  // min_updates 4, then confirm_updates 3 in a row
  EXPECT_NEAR(f.fittedAngularSpeedDegS(), 10, 2);
}

TEST(TargetFilter, ARecedingTargetIsMovingInDepth) {
  std::mt19937 rng(7);
  TargetFilter f;
  f.restart(noisyPoint(0.1, 0, 0.8, rng), 0);
  for (int k = 1; k < 15; ++k) f.update(noisyPoint(0.1, 0, 0.8 + 0.5 * k * kDt, rng), k * kDt);
  EXPECT_TRUE(f.moving());
  EXPECT_NEAR(f.fittedRadialSpeedMS(), 0.5, 0.15);
  EXPECT_LT(f.fittedAngularSpeedDegS(), 2);
}

TEST(TargetFilter, ThePredictionLeadsASinusoidWithLittleLag) {
  // 0.5 Hz, 8 deg of azimuth at 1.5 m, points 0.05 deg off: 40 ms ahead the prediction stays
  // within 0.25 deg RMS of the target's true direction then.
  std::mt19937 rng(11);
  const double amp = 8 * M_PI / 180, w = M_PI, lead = 0.04;
  TargetFilter f;
  f.restart(noisyPoint(0, 0, 1.5, rng), 0);
  double worst = 0, squares = 0;
  int n = 0;
  for (int k = 1; k < 300; ++k) {
    const double t = k * kDt;
    f.update(noisyPoint(amp * std::sin(w * t), 0, 1.5, rng), t);
    if (t < 1) continue;
    const Eigen::Vector3d p = f.positionAt(t + lead) - kOrigin;
    const double error =
        std::abs(std::atan2(p.y(), p.x()) - amp * std::sin(w * (t + lead))) * 180 / M_PI;
    worst = std::max(worst, error);
    squares += error * error;
    ++n;
  }
  // The measurement noise alone, extrapolated 40 ms by the velocity it leaves, is most of it.
  EXPECT_LT(std::sqrt(squares / n), 0.25);
  EXPECT_LT(worst, 0.75);
}

TEST(TargetFilter, ARebaseMovesThePointAndKeepsTheVelocity) {
  TargetFilter f;
  f.restart({1, 0, 0.08}, 0);
  for (int k = 1; k <= 20; ++k) f.update({1, 0.2 * k * kDt, 0.08}, k * kDt);
  const Eigen::Vector3d v = f.velocity();
  EXPECT_NEAR(v.y(), 0.2, 0.02);
  f.rebase({1, 0.5, 0.1}, 0.4);
  EXPECT_LT((f.positionAt(0.4) - Eigen::Vector3d(1, 0.5, 0.1)).norm(), 1e-9);
  EXPECT_NEAR(f.velocity().y(), v.y(), 0.03);
  EXPECT_FALSE(f.moving());  // the motion test starts again from the new point
}

}  // namespace
}  // namespace smart
