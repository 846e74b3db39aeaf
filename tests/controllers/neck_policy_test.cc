// NeckPolicy: the search waits while the neck turns fast or is far from its target (a bounded
// number of frames per target), the neck takes over a large eye turn after a fixation, and a
// stalled search turns the head home first, then aside, skipping the pose it is already in.
#include "controllers/neck_policy.h"

#include <gtest/gtest.h>

#include <cmath>

namespace smart {
namespace {

constexpr double kDeg = M_PI / 180;

HeadState stateAt(const JointVector& q, double neck_speed = 0) {
  HeadState s;
  s.angles = q;
  s.velocities[0] = neck_speed;
  return s;
}

TEST(NeckPolicy, TheSearchWaitsWhileTheNeckPansFast) {
  NeckPolicy neck(NeckParams{}, JointLimits{});
  neck.start(stateAt(JointVector::Zero()));
  EXPECT_TRUE(neck.searchWaits(stateAt(JointVector::Zero(), 0.5)));
  EXPECT_FALSE(neck.searchWaits(stateAt(JointVector::Zero(), 0.1)));
}

TEST(NeckPolicy, AFarTargetIsWaitedForAtMostSoManyFramesAndNotAgain) {
  NeckParams p;
  p.recenter_deg = 5;
  NeckPolicy neck(p, JointLimits{});
  neck.start(stateAt(JointVector::Zero()));
  // A fixation with the eyes turned 20 degrees: the neck is told to take it over.
  const auto turn = neck.afterFixation(stateAt(JointVector(0, 0, 20 * kDeg, 20 * kDeg)));
  ASSERT_TRUE(turn.has_value());
  EXPECT_NEAR(neck.panTarget(), 20 * kDeg, 1e-12);
  const HeadState stuck = stateAt(JointVector::Zero());  // the neck does not move
  int waited = 0;
  while (neck.searchWaits(stuck) && waited < 100) ++waited;
  EXPECT_EQ(waited, p.search_max_wait_frames);
  EXPECT_FALSE(neck.searchWaits(stuck)) << "the same target is not waited for again";
}

TEST(NeckPolicy, TheNeckTakesOverALargeEyeTurnOnly) {
  NeckPolicy neck(NeckParams{}, JointLimits{});
  neck.start(stateAt(JointVector::Zero()));
  EXPECT_FALSE(neck.afterFixation(stateAt(JointVector(0, 0, 8 * kDeg, 6 * kDeg))));
  const auto t = neck.afterFixation(stateAt(JointVector(0.1, 0.05, 16 * kDeg, 12 * kDeg)));
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR((*t)[0], 0.1 + 14 * kDeg, 1e-12) << "the neck turns by the eyes' mean pan";
  EXPECT_NEAR((*t)[2], 2 * kDeg, 1e-12) << "the eyes counter-rotate";
  EXPECT_NEAR((*t)[3], -2 * kDeg, 1e-12);
  EXPECT_EQ((*t)[1], 0.05);
}

TEST(NeckPolicy, AStallTurnsHomeThenAsideSkippingTheCurrentPose) {
  NeckParams p;
  NeckPolicy neck(p, JointLimits{});
  const JointVector away(30 * kDeg, 0.1, 0.05, -0.05);
  neck.start(stateAt(away));
  for (int k = 0; k < p.stalled_frames - 1; ++k) neck.countFrame();
  EXPECT_FALSE(neck.afterEmptySearch(away)) << "not stalled yet";
  neck.countFrame();
  const auto home = neck.afterEmptySearch(away);
  ASSERT_TRUE(home.has_value());
  EXPECT_TRUE(home->isZero()) << "the first stall turns home";
  EXPECT_EQ(neck.panTarget(), 0.0);
  for (int k = 0; k < p.stalled_frames; ++k) neck.countFrame();
  const auto aside = neck.afterEmptySearch(JointVector::Zero());
  ASSERT_TRUE(aside.has_value());
  EXPECT_NEAR((*aside)[0], p.stall_pans_deg[1] * kDeg, 1e-12);

  // A run that starts at home stalls first to the side: home is where it is.
  NeckPolicy fresh(p, JointLimits{});
  fresh.start(stateAt(JointVector::Zero()));
  for (int k = 0; k < p.stalled_frames; ++k) fresh.countFrame();
  const auto first = fresh.afterEmptySearch(JointVector::Zero());
  ASSERT_TRUE(first.has_value());
  EXPECT_NEAR((*first)[0], p.stall_pans_deg[1] * kDeg, 1e-12);
}

TEST(NeckPolicy, StallTurnsStayWithinTheLimits) {
  NeckParams p;
  p.stall_pans_deg = {0, 90};
  JointLimits limits;
  limits.upper[0] = 45 * kDeg;
  NeckPolicy neck(p, limits);
  neck.start(stateAt(JointVector::Zero()));
  for (int k = 0; k < p.stalled_frames; ++k) neck.countFrame();
  const auto t = neck.afterEmptySearch(JointVector::Zero());
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR((*t)[0], 45 * kDeg, 1e-12);
}

}  // namespace
}  // namespace smart
