// ObjectCentreFinder on rendered stereo pairs: from a landmark on an object's rim, the centroid
// of the disparity-specific pixels is the middle of the object's silhouette (segmentation truth);
// a plain wall has none.
#include "stereo/object_centre.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "sim/egl_context.h"
#include "sim/mujoco_head.h"
#include "sim/stereo_renderer.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

using test::Silhouette;
using test::silhouetteOf;

class ObjectCentreTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::makeTempDir("object-centre-test");
    scene_ = test::writeSceneWithHead(
        dir_, "objects.xml",
        "<geom name='wall' type='box' pos='4 0 1.2' size='0.05 4 2' material='wall_mat'/>\n"
        "<body name='ball_red' pos='1.0 0.12 1.22'><geom type='sphere' size='0.05' "
        "rgba='0.9 0.15 0.1 1'/></body>\n"
        "<body name='card_noise' pos='1.4 -0.15 1.15' euler='0 0 -0.1'><geom type='box' "
        "size='0.003 0.07 0.05' material='card_mat'/></body>\n"
        "<body name='ball_speckled' pos='1.8 0.36 1.04'><geom type='sphere' size='0.1' "
        "material='speckle_mat'/></body>\n"
        "<body name='card_plain' pos='1.1 -0.22 1.40' euler='0 0 -0.2'><geom type='box' "
        "size='0.003 0.05 0.035' rgba='0.1 0.8 0.8 1'/></body>",
        "<texture name='wall_tex' type='2d' builtin='flat' rgb1='0.7 0.72 0.75' width='64' "
        "height='64' mark='random' random='0.04' markrgb='0.6 0.62 0.65'/>\n"
        "<material name='wall_mat' texture='wall_tex' texrepeat='6 6'/>\n"
        "<texture name='card_tex' type='cube' builtin='flat' rgb1='0.2 0.5 0.9' width='128' "
        "height='128' mark='random' random='0.3' markrgb='0.95 0.95 0.95'/>\n"
        "<material name='card_mat' texture='card_tex'/>\n"
        "<texture name='speckle_tex' type='cube' builtin='flat' rgb1='0.33 0.28 0.53' "
        "rgb2='0.05 0.88 0.13' width='64' height='64' mark='random' random='0.23' "
        "markrgb='0.05 0.88 0.13'/>\n"
        "<material name='speckle_mat' texture='speckle_tex' specular='0.2'/>");
    sharedEglContext();
    head_ = new MujocoHead(scene_);
    // Eyes turned so that both objects are well inside both views.
    head_->setPose(JointVector(0, 0, 0.02, 0.06));
    StereoRenderer renderer(*head_, 320, 240);
    renderer.render(frame_, kRenderAll);
  }
  static void TearDownTestSuite() {
    delete head_;
    std::filesystem::remove_all(dir_);
  }
  static int idOf(const std::string& name) { return test::objectIdOf(*head_, name); }
  // From the rim of the object in the left image, with the true disparity of its centroid.
  static void expectCentreFoundFromTheRim(const std::string& name) {
    const int id = idOf(name);
    ASSERT_GE(id, 0);
    const Silhouette l = silhouetteOf(frame_.left.segmentation, id),
                     r = silhouetteOf(frame_.right.segmentation, id);
    ASSERT_GT(l.pixels, 50);
    ASSERT_GT(r.pixels, 50);
    ASSERT_GT(l.right_edge.x - l.centroid.x, 5) << "the rim must be away from the middle";
    const cv::Point2d at_slave = l.right_edge + (r.centroid - l.centroid);
    ObjectCentreFinder finder;
    const ObjectCentre c =
        finder.find(frame_.left.color, frame_.right.color, l.right_edge, at_slave, 40);
    ASSERT_TRUE(c.valid) << name;
    EXPECT_NEAR(c.master.x, l.centroid.x, 1.5) << name;
    EXPECT_NEAR(c.master.y, l.centroid.y, 1.5) << name;
    EXPECT_NEAR(c.slave.x, r.centroid.x, 2.0) << name;
    EXPECT_TRUE(c.filled) << name;
    EXPECT_TRUE(c.landmark_on_silhouette) << name;
  }
  static inline std::filesystem::path dir_, scene_;
  static inline MujocoHead* head_ = nullptr;
  static inline StereoFrame frame_;
};

TEST_F(ObjectCentreTest, PlainShadedBallIsCentredFromItsRim) {
  expectCentreFoundFromTheRim("ball_red");
}

TEST_F(ObjectCentreTest, TexturedCardIsCentredFromItsEdge) {
  expectCentreFoundFromTheRim("card_noise");
}

// Speckles finer than a pixel alias differently in each eye: the disparity-specific pixels
// cover the ball unevenly, yet the middle of their outline is the silhouette's.
TEST_F(ObjectCentreTest, SpeckledBallIsCentredFromItsRim) {
  expectCentreFoundFromTheRim("ball_speckled");
}

// A point on the wall a few pixels beside the ball, at the ball's disparity (where the axes
// meet when the eyes verge beside it): the ball is still found, the point is not on it.
TEST_F(ObjectCentreTest, APointBesideTheBallIsNotOnItsSilhouette) {
  const int id = idOf("ball_red");
  ASSERT_GE(id, 0);
  const Silhouette l = silhouetteOf(frame_.left.segmentation, id),
                   r = silhouetteOf(frame_.right.segmentation, id);
  const cv::Point2d beside = l.right_edge + cv::Point2d(6, 0);
  ASSERT_EQ(frame_.left.segmentation.at<uint16_t>(cv::Point(beside)), 0) << "on the wall";
  ObjectCentreFinder finder;
  const ObjectCentre c = finder.find(frame_.left.color, frame_.right.color, beside,
                                     beside + (r.centroid - l.centroid), 40);
  ASSERT_TRUE(c.valid);
  ASSERT_TRUE(c.filled);
  EXPECT_NEAR(c.master.x, l.centroid.x, 1.5);
  EXPECT_FALSE(c.landmark_on_silhouette);
}

// A landmark a pixel beside a plain card wider than the window: the disparity-specific pixels
// are its one vertical edge, so the fill starts on the edge's blurred band. The silhouette is
// the card beside the band (whose outline is at the landmark's depth), not the band itself, and
// the landmark is not on it (the axes would pass beside the card).
TEST_F(ObjectCentreTest, ALandmarkBesideAPlainCardFindsTheCard) {
  const int id = idOf("card_plain");
  ASSERT_GE(id, 0);
  const Silhouette l = silhouetteOf(frame_.left.segmentation, id),
                   r = silhouetteOf(frame_.right.segmentation, id);
  // The window (half 24 px) holds the card's middle and right edge, not its left edge.
  ASSERT_GT(l.right_edge.x - l.left_edge.x, 26);
  const cv::Point2d at = l.right_edge + cv::Point2d(1, 0);
  ObjectCentreParams params;
  params.resolve_edge_bands = true;
  ObjectCentreFinder finder(params);
  const ObjectCentre c = finder.find(frame_.left.color, frame_.right.color, at,
                                     at + (r.centroid - l.centroid), 24, 320);
  ASSERT_TRUE(c.valid);
  ASSERT_TRUE(c.filled);
  EXPECT_NEAR(c.master.x, l.centroid.x, 1.5);
  EXPECT_NEAR(c.master.y, l.centroid.y, 1.5);
  EXPECT_GT(c.radius_px, 0.4 * (l.right_edge.x - l.left_edge.x));
  EXPECT_FALSE(c.landmark_on_silhouette);
}

TEST_F(ObjectCentreTest, PlainWallHasNoDisparitySpecificPixels) {
  cv::Mat wall_l(240, 320, CV_8UC3, cv::Scalar(180, 184, 190)), wall_r = wall_l.clone();
  ObjectCentreFinder finder;
  EXPECT_FALSE(finder.find(wall_l, wall_r, {160, 120}, {150, 120}, 40).valid);
}

}  // namespace
}  // namespace smart
