// ObjectAim on a rendered card both eyes verge on: a landmark chosen near the card's rim is aimed
// towards its middle, a blob track at itself; the re-aim near convergence happens once per landmark
// and only close to it.
#include "controllers/object_aim.h"

#include <gtest/gtest.h>

#include "controllers/verged_card.h"

namespace smart {
namespace {

constexpr double kIorPx = 40;

StereoLandmark landmarkAt(double dx, double dy) {
  StereoLandmark l;
  l.master = Eye::Left;
  l.position[0] = l.position[1] = {159.5 + dx, 119.5 + dy};
  l.master_region.x = l.position[0].x;
  l.master_region.y = l.position[0].y;
  l.master_region.radius = kIorPx;
  l.ncc = 0.95;
  return l;
}

// The card rendered once per test, and a tracker started on a landmark of it.
class ObjectAimTest : public ::testing::Test {
 protected:
  // Starts the tracker on the landmark (dx, dy) px from the card's middle; false with the reason.
  ::testing::AssertionResult startAt(double dx, double dy) {
    landmark = landmarkAt(dx, dy);
    std::string reason;
    if (tracker.start(card.color, landmark, &reason)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << reason;
  }
  test::VergedCard card;
  LandmarkTracker tracker;
  StereoLandmark landmark;
};

// At the choice the middle is looked for in a window of 0.6 IOR radii around the landmark, which
// a landmark near the rim sees only part of the card in: the aim moves well towards the middle.
TEST_F(ObjectAimTest, ALandmarkNearTheRimIsAimedTowardsTheMiddle) {
  for (const double dx : {-30.0, 30.0}) {
    ObjectAim aim(AimParams{}, ObjectCentreParams{});
    ASSERT_TRUE(startAt(dx, 0));
    ASSERT_EQ(tracker.mode(), LandmarkTracker::Mode::Template) << "textured there";
    const cv::Point2d offset = aim.offsetAtChoice(card.color, landmark, tracker, kIorPx);
    EXPECT_LT(std::hypot(dx + offset.x, offset.y), 0.65 * std::abs(dx)) << dx;

    AimParams off;
    off.at_object_centre = false;
    ObjectAim plain(off, ObjectCentreParams{});
    EXPECT_EQ(plain.offsetAtChoice(card.color, landmark, tracker, kIorPx), cv::Point2d(0, 0));
  }
}

TEST_F(ObjectAimTest, ABlobTrackAimsAtItsOwnCentroid) {
  ObjectAim aim(AimParams{}, ObjectCentreParams{});
  ASSERT_TRUE(startAt(0, 0));
  ASSERT_EQ(tracker.mode(), LandmarkTracker::Mode::Blob) << "a plain patch of the card there";
  EXPECT_EQ(aim.offsetAtChoice(card.color, landmark, tracker, kIorPx), cv::Point2d(0, 0));
}

ConvergenceReading reading(double left_deg, double right_deg, double vertical_deg) {
  ConvergenceReading r;
  r.horizontal_deg[0] = left_deg;
  r.horizontal_deg[1] = right_deg;
  r.vertical_deg = vertical_deg;
  return r;
}

TEST_F(ObjectAimTest, TheReaimHappensOnceAndOnlyCloseToTheLandmarkWithSharpImages) {
  AimParams p;
  p.reanchor_inside = false;
  ObjectAim aim(p, ObjectCentreParams{});
  ASSERT_TRUE(startAt(-22, -20));
  AimedLandmark aimed;
  aim.offsetAtChoice(card.color, landmark, tracker, kIorPx);  // arms the re-aim
  aimed.follow(tracker);  // the aim stays on the landmark (no offset)
  const ConvergenceReading far = reading(2.0, 0.2, 0.1), close = reading(0.5, -0.4, 0.2);
  const double sharp = 0.5 * p.reaim_max_smear_px, smeared = 3 * p.reaim_max_smear_px;
  EXPECT_FALSE(aim.reaimNearConvergence(card.color, far, sharp, kIorPx, tracker, aimed));
  EXPECT_FALSE(aim.reaimNearConvergence(card.color, close, smeared, kIorPx, tracker, aimed))
      << "the images smeared by the gaze's turn";
  EXPECT_EQ(aimed.offset, cv::Point2d(0, 0));
  ASSERT_TRUE(aim.reaimNearConvergence(card.color, close, sharp, kIorPx, tracker, aimed));
  EXPECT_NEAR(aimed.position[0].x, 159.5, 4) << "onto the card's middle";
  EXPECT_NEAR(aimed.position[0].y, 119.5, 4);
  EXPECT_EQ(aimed.position[0], aimed.feature[0] + aimed.offset);
  EXPECT_FALSE(aim.reaimNearConvergence(card.color, close, sharp, kIorPx, tracker, aimed))
      << "once";
}

TEST_F(ObjectAimTest, TheConvergedExtentCoversTheCard) {
  ObjectAim aim(AimParams{}, ObjectCentreParams{});
  ASSERT_TRUE(startAt(0, 0));
  AimedLandmark aimed;
  aimed.follow(tracker);
  const double extent = aim.convergedExtentPx(card.color, aimed, ObjectCentre{}, tracker, kIorPx);
  EXPECT_GE(extent, tracker.extentPx());
  EXPECT_GE(extent, 25) << "the card reaches about 35 px from its middle";
  EXPECT_LE(extent, 1.5 * kIorPx + tracker.extentPx());
}

}  // namespace
}  // namespace smart
