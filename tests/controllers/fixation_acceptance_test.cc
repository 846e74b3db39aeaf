// FixationAcceptance on a rendered card both eyes verge on: its middle is accepted, views that
// differ, a return to a fixated region and a point on the wall are rejected, a point near
// its rim moves the aim onto the middle once per landmark.
#include "controllers/fixation_acceptance.h"

#include <gtest/gtest.h>

#include "controllers/verged_card.h"

namespace smart {
namespace {

class FixationAcceptanceTest : public ::testing::Test {
 protected:
  FixationAcceptance acceptance{AcceptanceParams{}, AimParams{}, ObjectCentreParams{}};
  test::VergedCard card;
  static constexpr double kIorPx = 40;  // a sixth of the image height, as the scan path's
  static constexpr double kGoodNcc[2] = {0.95, 0.93};

  // The aim dx pixels right of the image centre in both eyes.
  static AimedLandmark aimAt(double dx, double dy = 0) {
    AimedLandmark a;
    a.position[0] = a.position[1] = a.feature[0] = a.feature[1] = {159.5 + dx, 119.5 + dy};
    return a;
  }
};

TEST_F(FixationAcceptanceTest, TheCardsMiddleIsAFixation) {
  const FixationVerdict v = acceptance.judge(card.color, aimAt(0), kGoodNcc, nullptr, kIorPx);
  EXPECT_EQ(v.kind, FixationVerdict::Kind::Accept) << v.reason;
  EXPECT_TRUE(v.here.valid && v.here.filled);
}

TEST_F(FixationAcceptanceTest, ViewsThatDifferAreRejected) {
  const double ncc[2] = {0.95, 0.5};
  const FixationVerdict v = acceptance.judge(card.color, aimAt(0), ncc, nullptr, kIorPx);
  EXPECT_EQ(v.kind, FixationVerdict::Kind::Reject);
  EXPECT_EQ(v.reason, "the two eyes' views differ after vergence");
}

TEST_F(FixationAcceptanceTest, AReturnToAFixatedRegionIsRejected) {
  const IorPlace fixated{Eigen::Vector3d(1, 0, 1.2), 0.1, INFINITY, 4};
  const FixationVerdict v = acceptance.judge(card.color, aimAt(0), kGoodNcc, &fixated, kIorPx);
  EXPECT_EQ(v.kind, FixationVerdict::Kind::Reject);
  EXPECT_TRUE(v.returned);
  EXPECT_NE(v.reason.find("fixation #4"), std::string::npos) << v.reason;
}

TEST_F(FixationAcceptanceTest, APointOnTheWallIsRejected) {
  // 90 px right of the centre: the wall, 3.2 m away, nothing bounded around it.
  const FixationVerdict v = acceptance.judge(card.color, aimAt(90), kGoodNcc, nullptr, kIorPx);
  EXPECT_EQ(v.kind, FixationVerdict::Kind::Reject);
  EXPECT_EQ(v.reason, "no bounded object around the fixated point");
}

TEST_F(FixationAcceptanceTest, NearTheRimTheAimMovesOntoTheMiddleOncePerLandmark) {
  // The card spans +-35 px, its silhouette's radius (to a corner) about 49 px: (25, 20) px from
  // its middle is on it but near the rim (beyond rim_share 0.6 of the radius).
  const FixationVerdict v = acceptance.judge(card.color, aimAt(25, 20), kGoodNcc, nullptr, kIorPx);
  ASSERT_EQ(v.kind, FixationVerdict::Kind::MoveAim) << v.reason;
  EXPECT_LT(std::hypot(25 + v.move.x, 20 + v.move.y), 4) << "onto the middle";
  const FixationVerdict again =
      acceptance.judge(card.color, aimAt(25, 20), kGoodNcc, nullptr, kIorPx);
  EXPECT_NE(again.kind, FixationVerdict::Kind::MoveAim) << "the aim moves once";
  acceptance.restart();
  EXPECT_EQ(acceptance.judge(card.color, aimAt(25, 20), kGoodNcc, nullptr, kIorPx).kind,
            FixationVerdict::Kind::MoveAim)
      << "a new landmark may move it again";
}

}  // namespace
}  // namespace smart
