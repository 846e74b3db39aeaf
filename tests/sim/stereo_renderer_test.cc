// StereoRenderer against the pinhole model: projection, metric depth, segmentation, image
// orientation and channel order, at several head poses and both resolutions; generated walls.
#include "sim/stereo_renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/image_io.h"
#include "sim/egl_context.h"
#include "sim/scene_generator.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

// A small red sphere at a known world position, a wall behind it.
constexpr double kRadius = 0.006;
const Eigen::Vector3d kTarget(1.0, 0.07, 1.25);

class StereoRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::makeTempDir("render-test");
    scene_ = test::writeSceneWithHead(
        dir_, "target.xml",
        "<geom name='wall' type='box' pos='3 0 1.2' size='0.05 3 2' rgba='0.5 0.5 0.5 1'/>\n"
        "<body name='target_ball' pos='1.0 0.07 1.25'><geom type='sphere' size='0.006' "
        "rgba='1 0 0 1'/></body>\n"
        "<body name='card_1' pos='1.5 -0.3 1.1' euler='0 0 -0.2'><geom type='box' "
        "size='0.003 0.1 0.1' rgba='0 0 1 1'/></body>");
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static inline std::filesystem::path dir_, scene_;
};

// Depth along the optical axis of the first hit of the ray through (u, v) with the sphere.
double raySphereDepth(const PinholeCamera& cam, double u, double v, const Eigen::Vector3d& c,
                      double r) {
  const Eigen::Vector3d d = cam.ray(u, v);  // d.z() == 1, so t is the depth
  const double a = d.squaredNorm(), b = -2 * d.dot(c), k = c.squaredNorm() - r * r;
  const double disc = b * b - 4 * a * k;
  return disc < 0 ? NAN : (-b - std::sqrt(disc)) / (2 * a);
}

void expectTargetWhereThePinholeModelSaysIt(const std::filesystem::path& scene, int width,
                                            int height, const JointVector& q) {
  sharedEglContext();
  MujocoHead head(scene);
  head.setPose(q);
  StereoRenderer renderer(head, width, height);
  StereoFrame frame;
  renderer.render(frame, kRenderAll);
  const SceneObject* ball = nullptr;
  for (const SceneObject& o : head.objects())
    if (o.name == "target_ball") ball = &o;
  ASSERT_NE(ball, nullptr);
  for (Eye e : {Eye::Left, Eye::Right}) {
    const EyeImage& img = frame.eye(e);
    ASSERT_EQ(img.color.type(), CV_8UC3);
    ASSERT_EQ(img.depth.type(), CV_32FC1);
    ASSERT_EQ(img.segmentation.type(), CV_16UC1);
    const Eigen::Vector3d p_cam = img.world_T_camera.inverse() * kTarget;
    ASSERT_GT(p_cam.z(), 0);
    const Eigen::Vector2d uv = img.camera.project(p_cam);
    // Centroid of the ball's segmentation mask (pixel centres at +0.5).
    double su = 0, sv = 0, n = 0;
    for (int y = 0; y < img.segmentation.rows; ++y)
      for (int x = 0; x < img.segmentation.cols; ++x)
        if (img.segmentation.at<uint16_t>(y, x) == ball->id) {
          su += x + 0.5;
          sv += y + 0.5;
          n += 1;
        }
    ASSERT_GT(n, 0) << kEyeNames[static_cast<int>(e)] << " eye does not see the ball";
    EXPECT_NEAR(su / n, uv.x(), 1.0) << kEyeNames[static_cast<int>(e)];
    EXPECT_NEAR(sv / n, uv.y(), 1.0) << kEyeNames[static_cast<int>(e)];
    const int px = static_cast<int>(std::floor(uv.x())), py = static_cast<int>(std::floor(uv.y()));
    EXPECT_EQ(img.segmentation.at<uint16_t>(py, px), ball->id);
    const double expected = raySphereDepth(img.camera, px + 0.5, py + 0.5, p_cam, kRadius);
    EXPECT_NEAR(img.depth.at<float>(py, px), expected, 0.01 * expected);
    const cv::Vec3b bgr = img.color.at<cv::Vec3b>(py, px);
    EXPECT_GT(bgr[2], 2 * bgr[1]) << "red ball must be red in BGR order";
    EXPECT_GT(bgr[2], 2 * bgr[0]);
  }
}

TEST_F(StereoRendererTest, TargetProjectsWherePinholePredictsAtRest) {
  expectTargetWhereThePinholeModelSaysIt(scene_, 320, 240, JointVector::Zero());
}

TEST_F(StereoRendererTest, TargetProjectsWherePinholePredictsWithTurnedJoints) {
  expectTargetWhereThePinholeModelSaysIt(scene_, 320, 240, JointVector(0.05, 0.08, 0.12, -0.06));
}

TEST_F(StereoRendererTest, TargetProjectsWherePinholePredictsAt640x480) {
  expectTargetWhereThePinholeModelSaysIt(scene_, 640, 480, JointVector(-0.03, -0.05, 0.02, 0.09));
}

TEST_F(StereoRendererTest, IntrinsicsComeFromTheModelsFieldOfView) {
  MujocoHead head(scene_);
  const PinholeCamera c = head.cameraIntrinsics(Eye::Left, 320, 240);
  EXPECT_NEAR(c.horizontalFov() * 180 / M_PI, 50.0, 0.05);
  EXPECT_DOUBLE_EQ(c.fx, c.fy);
  EXPECT_DOUBLE_EQ(c.cx, 160);
  EXPECT_DOUBLE_EQ(c.cy, 120);
  EXPECT_DOUBLE_EQ(head.cameraIntrinsics(Eye::Left, 640, 480).fx, 2 * c.fx);
}

TEST_F(StereoRendererTest, WallDepthIsMetricAndBackgroundIsNoObject) {
  sharedEglContext();
  MujocoHead head(scene_);
  StereoRenderer renderer(head, 320, 240);
  StereoFrame frame;
  renderer.render(frame, kRenderAll);
  // Top-left pixel: the wall (x = 2.95 m plane); depth along the axis = 2.95 - camera x.
  const double expected = 2.95 - frame.left.world_T_camera.translation().x();
  EXPECT_NEAR(frame.left.depth.at<float>(2, 2), expected, 0.01 * expected);
  EXPECT_EQ(frame.left.segmentation.at<uint16_t>(2, 2), 0);
}

// Mean absolute grey difference between vertically and between horizontally adjacent pixels
// that are both on the back wall (depth within 1 % of the wall's, no object).
std::pair<double, double> wallGradients(const EyeImage& image, double wall_depth) {
  cv::Mat grey;
  cv::cvtColor(image.color, grey, cv::COLOR_BGR2GRAY);
  auto on_wall = [&](int y, int x) {
    return std::abs(image.depth.at<float>(y, x) - wall_depth) < 0.01 * wall_depth &&
           image.segmentation.at<uint16_t>(y, x) == 0;
  };
  double vertical = 0, horizontal = 0;
  int nv = 0, nh = 0;
  for (int y = 0; y + 1 < grey.rows; ++y)
    for (int x = 0; x + 1 < grey.cols; ++x) {
      if (!on_wall(y, x)) continue;
      const int g = grey.at<uint8_t>(y, x);
      if (on_wall(y + 1, x)) vertical += std::abs(g - grey.at<uint8_t>(y + 1, x)), ++nv;
      if (on_wall(y, x + 1)) horizontal += std::abs(g - grey.at<uint8_t>(y, x + 1)), ++nh;
    }
  EXPECT_GT(nv, 1000);
  EXPECT_GT(nh, 1000);
  return {vertical / std::max(nv, 1), horizontal / std::max(nh, 1)};
}

TEST_F(StereoRendererTest, GeneratedWallsAreSpeckledNotStriped) {
  // MuJoCo maps a 2D texture onto a box by its local x and y: a wall facing the head along its
  // local x showed its random marks smeared into vertical stripes (no vertical variation).
  sharedEglContext();
  for (bool busy : {false, true}) {
    SceneGeneratorOptions o;
    o.seed = 3;
    o.busy_background = busy;
    const std::filesystem::path file = dir_ / "generated.xml";
    o.head_include = headIncludePathFor(file, headModelFile());
    std::ofstream(file) << generateScene(o);
    MujocoHead head(file);
    StereoRenderer renderer(head, 320, 240);
    StereoFrame frame;
    renderer.render(frame, kRenderAll);
    const double wall_face_x = o.max_depth_m + 1.5 - 0.05;
    const auto [vertical, horizontal] =
        wallGradients(frame.left, wall_face_x - frame.left.world_T_camera.translation().x());
    EXPECT_GT(horizontal, busy ? 0.5 : 0.2) << "busy " << busy;
    EXPECT_GT(vertical, 0.5 * horizontal)
        << "busy " << busy << ": vertical " << vertical << ", horizontal " << horizontal;
  }
}

TEST_F(StereoRendererTest, RefusesAResolutionAboveTheOffscreenBuffer) {
  sharedEglContext();
  MujocoHead head(scene_);
  try {
    StereoRenderer renderer(head, 1280, 960);
    FAIL() << "expected SmartError";
  } catch (const SmartError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("above the offscreen buffer 640x480"));
  }
}

}  // namespace
}  // namespace smart
