// LandmarkTracker::reanchorInside on rendered stereo pairs: a track started on a near card's
// edge, whose template holds the busy wall behind it, moves inside the card and then gives the
// card's own disparity (segmentation truth) to half a pixel, textured (template) or plain (blob);
// and on a drawn shaded cylinder, whose inside cannot localise a template along its height.
#include "stereo/landmark_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <random>

#include "sim/egl_context.h"
#include "sim/mujoco_head.h"
#include "sim/stereo_renderer.h"
#include "stereo/template_matching.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

using test::Silhouette;
using test::silhouetteOf;

class LandmarkTrackerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::makeTempDir("landmark-tracker-test");
    // Two cards 0.45 m in front of the eyes (about 90 px of disparity) and a wall of coarse
    // random marks 3 m behind them (about 14 px): a template on a card's edge holds both.
    scene_ = test::writeSceneWithHead(
        dir_, "near_cards.xml",
        "<geom name='wall' type='box' pos='3.5 0 1.2' size='0.05 4 2' material='wall_mat'/>\n"
        "<body name='card_textured' pos='0.48 0.07 1.2'><geom type='box' "
        "size='0.002 0.03 0.022' material='card_mat'/></body>\n"
        "<body name='card_plain' pos='0.48 -0.08 1.2'><geom type='box' "
        "size='0.002 0.03 0.022' rgba='0.85 0.55 0.1 1'/></body>",
        "<texture name='wall_tex' type='2d' builtin='flat' rgb1='0.6 0.62 0.66' width='32' "
        "height='32' mark='random' random='0.3' markrgb='0.2 0.22 0.25'/>\n"
        "<material name='wall_mat' texture='wall_tex' texrepeat='8 8'/>\n"
        "<texture name='card_tex' type='cube' builtin='flat' rgb1='0.2 0.5 0.9' width='12' "
        "height='12' mark='random' random='0.4' markrgb='0.95 0.95 0.95'/>\n"
        "<material name='card_mat' texture='card_tex'/>");
    sharedEglContext();
    head_ = new MujocoHead(scene_);
    StereoRenderer renderer(*head_, 320, 240);
    renderer.render(frame_, kRenderAll);
  }
  static void TearDownTestSuite() {
    delete head_;
    std::filesystem::remove_all(dir_);
  }
  static int idOf(const std::string& name) { return test::objectIdOf(*head_, name); }
  // Starts on the card's left edge (the landmark a saliency map picks) and re-anchors at the
  // card's middle, 0.5 of its half-height as the template's largest half-size.
  static void expectInsideDisparity(const std::string& name, LandmarkTracker::Mode mode) {
    const int id = idOf(name);
    ASSERT_GE(id, 0);
    const Silhouette l = silhouetteOf(frame_.left.segmentation, id),
                     r = silhouetteOf(frame_.right.segmentation, id);
    ASSERT_GT(l.pixels, 200) << name;
    ASSERT_GT(r.pixels, 200) << name;
    const std::array<cv::Mat, 2> images = {frame_.left.color, frame_.right.color};
    StereoLandmark landmark;
    landmark.master = Eye::Left;
    // Two pixels outside the edge, on the wall: where a saliency peak on a silhouette lies.
    landmark.position[0] = l.left_edge - cv::Point2d(2, 0);
    landmark.position[1] = r.left_edge - cv::Point2d(2, 0);
    landmark.ncc = 1;
    LandmarkTracker tracker;
    std::string reason;
    ASSERT_TRUE(tracker.start(images, landmark, &reason)) << reason;
    ASSERT_EQ(tracker.mode(), LandmarkTracker::Mode::Template) << name << ": starts on the edge";
    // The middle as the controller estimates it: roughly (a pixel or two off is what the object
    // centre finder leaves).
    const std::array<cv::Point2d, 2> middle = {l.centroid + cv::Point2d(1.2, -0.8),
                                               r.centroid + cv::Point2d(-1.0, 0.6)};
    ASSERT_TRUE(tracker.reanchorInside(images, Eye::Left, middle, 7)) << name;
    EXPECT_EQ(tracker.mode(), mode) << name;
    const double disparity = tracker.position(0).x - tracker.position(1).x;
    const double true_disparity = l.centroid.x - r.centroid.x;
    EXPECT_NEAR(disparity, true_disparity, 0.5) << name;
    EXPECT_NEAR(tracker.position(0).y - tracker.position(1).y, l.centroid.y - r.centroid.y, 0.5)
        << name;
    // Tracking on from there keeps the card's disparity.
    ASSERT_TRUE(tracker.update(images, {tracker.position(0), tracker.position(1)})) << name;
    EXPECT_NEAR(tracker.position(0).x - tracker.position(1).x, true_disparity, 0.5) << name;
  }
  static inline std::filesystem::path dir_, scene_;
  static inline MujocoHead* head_ = nullptr;
  static inline StereoFrame frame_;
};

TEST_F(LandmarkTrackerTest, TexturedNearCardIsTrackedInsideByTemplate) {
  expectInsideDisparity("card_textured", LandmarkTracker::Mode::Template);
}

TEST_F(LandmarkTrackerTest, PlainNearCardIsTrackedInsideByItsBlob) {
  expectInsideDisparity("card_plain", LandmarkTracker::Mode::Blob);
}

// In blob mode there is no template to move: the call changes nothing.
TEST_F(LandmarkTrackerTest, ABlobTrackIsNotReanchored) {
  const int id = idOf("card_plain");
  const Silhouette l = silhouetteOf(frame_.left.segmentation, id),
                   r = silhouetteOf(frame_.right.segmentation, id);
  const std::array<cv::Mat, 2> images = {frame_.left.color, frame_.right.color};
  StereoLandmark landmark;
  landmark.position[0] = l.centroid;
  landmark.position[1] = r.centroid;
  LandmarkTracker tracker;
  ASSERT_TRUE(tracker.start(images, landmark, nullptr));
  ASSERT_EQ(tracker.mode(), LandmarkTracker::Mode::Blob);
  const cv::Point2d before = tracker.position(1);
  EXPECT_FALSE(tracker.reanchorInside(images, Eye::Left, {l.centroid, r.centroid}, 7));
  EXPECT_EQ(tracker.position(1), before);
}

// A green cylinder standing on a grey wall of dark marks, as an eye sees it: its columns shaded
// from the rims to a bright middle, alike all down its height (x0: its left rim, 24 px wide,
// rows 40 to 199).
cv::Mat shadedCylinder(int x0) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(150, 152, 155));
  std::mt19937 marks(7);
  std::uniform_int_distribution<int> x(0, 315), y(0, 235);
  for (int i = 0; i < 300; ++i)
    cv::rectangle(image, cv::Rect(x(marks), y(marks), 4, 4), cv::Scalar(60, 62, 65), cv::FILLED);
  for (int c = 0; c < 24; ++c) {
    const double shade = std::sin(M_PI * (c + 0.5) / 24);
    image(cv::Rect(x0 + c, 40, 1, 160)).setTo(cv::Scalar(30, 60 + 150 * shade, 30));
  }
  return image;
}

TEST(LandmarkTrackerInside, AShadedCylinderMatchesItselfAlongItsHeightOnly) {
  const cv::Mat image = shadedCylinder(140);
  cv::Mat scratch;
  const cv::Vec2d inside = shiftedSelfNcc(image, {151.5, 120}, 7, 3, scratch);
  EXPECT_GT(inside[1], 0.99) << "shifted along the height it is the same patch";
  EXPECT_LT(inside[0], 0.9) << "shifted across, the shading moves";
  const cv::Vec2d corner = shiftedSelfNcc(image, {140, 40}, 7, 3, scratch);
  EXPECT_LT(std::max(corner[0], corner[1]), 0.9) << "at its top left corner the patch has both";
  EXPECT_EQ(shiftedSelfNcc(image, {2, 120}, 7, 3, scratch), cv::Vec2d(-1, -1)) << "off the image";
}

// The track started on the cylinder's top left corner (a template localises it both ways) is not
// moved inside, where it would slide up and down the cylinder with the image noise.
TEST(LandmarkTrackerInside, AStructurelessInsideIsNotAnchoredOn) {
  const std::array<cv::Mat, 2> images = {shadedCylinder(140), shadedCylinder(120)};
  StereoLandmark landmark;
  landmark.master = Eye::Left;
  landmark.position[0] = {138, 38};  // just outside the corner, on the wall
  landmark.position[1] = {118, 38};
  landmark.ncc = 1;
  LandmarkTracker tracker;
  std::string reason;
  ASSERT_TRUE(tracker.start(images, landmark, &reason)) << reason;
  ASSERT_EQ(tracker.mode(), LandmarkTracker::Mode::Template);
  const cv::Point2d before[2] = {tracker.position(0), tracker.position(1)};
  EXPECT_FALSE(tracker.reanchorInside(images, Eye::Left,
                                      {cv::Point2d(151.5, 120), cv::Point2d(131.5, 120)}, 7));
  EXPECT_EQ(tracker.position(0), before[0]);
  EXPECT_EQ(tracker.position(1), before[1]);
  // Allowed any self-match, the same call anchors on the inside.
  TrackerParams any;
  any.reanchor_max_self_ncc = 1;
  LandmarkTracker loose(any);
  ASSERT_TRUE(loose.start(images, landmark, &reason)) << reason;
  EXPECT_TRUE(loose.reanchorInside(images, Eye::Left,
                                   {cv::Point2d(151.5, 120), cv::Point2d(131.5, 120)}, 7));
}

// A walker's torso as an eye sees it: a plain red face 40 x 90 px on a grey wall, its middle at
// x; with an arm, a brighter red bar 8 px wide down its middle (its lit side, cut from the torso
// by a shading step the blob's fill does not cross).
cv::Mat torso(int x, bool arm) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(180, 182, 185));
  image(cv::Rect(x - 20, 60, 40, 90)).setTo(cv::Scalar(30, 30, 145));
  if (arm) image(cv::Rect(x - 4, 70, 8, 70)).setTo(cv::Scalar(36, 36, 170));
  return image;
}

// The arm swings in front of the torso's middle, where the track predicts the torso: the blob
// there is the arm's (a fifth of the area: not the face tracked). Looked for around the
// prediction, the torso is found, its centroid within a pixel of the face's middle; without
// the search around (blob_reseed_box_share 0), the track is lost.
TEST(LandmarkTrackerBlob, AFaceCoveredAtItsPredictionByAnotherIsFoundAroundIt) {
  const std::array<cv::Mat, 2> standing = {torso(150, false), torso(140, false)};
  StereoLandmark landmark;
  landmark.master = Eye::Left;
  landmark.position[0] = {150, 105};
  landmark.position[1] = {140, 105};
  LandmarkTracker tracker;
  std::string reason;
  ASSERT_TRUE(tracker.start(standing, landmark, &reason)) << reason;
  ASSERT_EQ(tracker.mode(), LandmarkTracker::Mode::Blob);
  TrackerParams no_reseed;
  no_reseed.blob_reseed_box_share = 0;
  LandmarkTracker plain(no_reseed);
  ASSERT_TRUE(plain.start(standing, landmark, &reason)) << reason;

  const std::array<cv::Mat, 2> walking = {torso(154, true), torso(144, true)};
  const std::array<cv::Point2d, 2> predicted = {cv::Point2d(154, 105), cv::Point2d(144, 105)};
  ASSERT_TRUE(tracker.update(walking, predicted));
  // The torso less the arm: its middle column is gone, the centroid stays at the face's middle.
  EXPECT_NEAR(tracker.position(0).x, 153.5, 1.0);
  EXPECT_NEAR(tracker.position(1).x, 143.5, 1.0);
  EXPECT_NEAR(tracker.position(0).y, 104.5, 1.0);
  EXPECT_FALSE(plain.update(walking, predicted));
}

// A grey image with a textured disc of radius 24 * scale px at its centre: the same texture seen
// from 1 / scale times as far.
cv::Mat texturedDisc(double scale) {
  cv::Mat texture(64, 64, CV_8UC3);
  cv::RNG rng(5);
  rng.fill(texture, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(texture, texture, cv::Size(5, 5), 1.2);
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
  const int side = static_cast<int>(std::lround(64 * scale)) | 1;
  cv::Mat scaled;
  cv::resize(texture, scaled, cv::Size(side, side), 0, 0, cv::INTER_AREA);
  cv::Mat mask(side, side, CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {side / 2, side / 2}, static_cast<int>(24 * scale), 255, -1);
  scaled.copyTo(image(cv::Rect(160 - side / 2, 120 - side / 2, side, side)), mask);
  return image;
}

// A template track of a target that recedes to 1.6 times its distance: matched at the size it
// was cut, it is lost; matched at 1 / 1.6 of it (setTemplateScale), it is found where it is. A
// copy (copyStateFrom) goes on with its own template when the original cuts another.
TEST(LandmarkTrackerScale, ATemplateMatchedAtTheTargetsSizeFollowsItInDepth) {
  const std::array<cv::Mat, 2> near = {texturedDisc(1), texturedDisc(1)};
  StereoLandmark landmark;
  landmark.master = Eye::Left;
  landmark.position[0] = landmark.position[1] = {160, 120};
  landmark.ncc = 1;
  LandmarkTracker tracker;
  std::string reason;
  ASSERT_TRUE(tracker.start(near, landmark, &reason)) << reason;
  ASSERT_EQ(tracker.mode(), LandmarkTracker::Mode::Template);
  const int cuts = tracker.templateCuts();
  LandmarkTracker copy;
  copy.copyStateFrom(tracker);

  const std::array<cv::Mat, 2> far = {texturedDisc(1 / 1.6), texturedDisc(1 / 1.6)};
  const std::array<cv::Point2d, 2> at = {cv::Point2d(160, 120), cv::Point2d(160, 120)};
  EXPECT_FALSE(tracker.update(far, at)) << "NCC " << tracker.score(0);
  tracker.setTemplateScale(1 / 1.6);
  EXPECT_EQ(tracker.templateCuts(), cuts) << "a scale is not a cut";
  ASSERT_TRUE(tracker.update(far, at)) << "NCC " << tracker.score(0);
  for (int e = 0; e < 2; ++e) {
    EXPECT_NEAR(tracker.position(e).x, 160, 1.0);
    EXPECT_NEAR(tracker.position(e).y, 120, 1.0);
  }

  // The original starts on the far image (a new cut); the copy still holds the near template.
  ASSERT_TRUE(tracker.start(far, landmark, &reason)) << reason;
  EXPECT_GT(tracker.templateCuts(), cuts);
  EXPECT_TRUE(copy.update(near, at)) << "NCC " << copy.score(0);
  EXPECT_FALSE(copy.update(far, at));
}

}  // namespace
}  // namespace smart
