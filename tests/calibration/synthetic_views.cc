#include "calibration/synthetic_views.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

namespace smart::test {
namespace {

// The pose of the board in one eye's frame.
void eyePose(const SyntheticRig& rig, int eye, const BoardPose& pose, cv::Matx33d& R,
             cv::Vec3d& t) {
  cv::Rodrigues(pose.rvec, R);
  t = pose.tvec;
  if (eye == 1) {
    R = rig.R * R;
    t = rig.R * t + rig.T;
  }
}

bool insideWithMargin(const std::vector<cv::Point2f>& points, cv::Size size, float margin) {
  for (const cv::Point2f& p : points)
    if (!(p.x >= margin && p.y >= margin && p.x <= size.width - 1 - margin &&
          p.y <= size.height - 1 - margin))
      return false;
  return true;
}

}  // namespace

SyntheticRig typicalRig(cv::Size size, bool distorted) {
  const double s = size.width / 640.0;
  SyntheticRig rig;
  rig.size = size;
  rig.K[0] = cv::Matx33d(520 * s, 0, 318 * s, 0, 522 * s, 243 * s, 0, 0, 1);
  rig.K[1] = cv::Matx33d(515 * s, 0, 325 * s, 0, 516 * s, 236 * s, 0, 0, 1);
  rig.D[0] = (cv::Mat_<double>(1, 5) << -0.25, 0.08, 0.001, -0.0005, 0);
  rig.D[1] = (cv::Mat_<double>(1, 5) << -0.22, 0.06, -0.0008, 0.0004, 0);
  if (!distorted)
    for (cv::Mat& d : rig.D) d = cv::Mat::zeros(1, 5, CV_64F);
  cv::Rodrigues(cv::Vec3d(0.01, -0.03, 0.005), rig.R);
  rig.T = cv::Vec3d(-0.12, 0.001, -0.002);
  return rig;
}

std::vector<BoardPose> randomBoardPoses(const SyntheticRig& rig, const ChessboardSpec& board,
                                        int count, uint32_t seed, double near_m, double far_m) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  const double w = board.inner_corners.width, h = board.inner_corners.height, sq = board.square_m;
  // The outer squares' far corners too: the detector needs the whole board and a border.
  const std::vector<cv::Point3f> outer = {
      {static_cast<float>(-1.5 * sq), static_cast<float>(-1.5 * sq), 0},
      {static_cast<float>((w + 0.5) * sq), static_cast<float>(-1.5 * sq), 0},
      {static_cast<float>(-1.5 * sq), static_cast<float>((h + 0.5) * sq), 0},
      {static_cast<float>((w + 0.5) * sq), static_cast<float>((h + 0.5) * sq), 0}};
  std::vector<BoardPose> poses;
  while (static_cast<int>(poses.size()) < count) {
    const double z = near_m + (far_m - near_m) * unit(rng);
    // Out of the image plane at most 0.6 rad (34 degrees): beyond, the detector loses small boards.
    cv::Vec3d tilt(0.6 * (2 * unit(rng) - 1), 0.6 * (2 * unit(rng) - 1),
                   0.35 * (2 * unit(rng) - 1));
    const double out_of_plane = std::hypot(tilt[0], tilt[1]);
    if (out_of_plane > 0.6) {
      tilt[0] *= 0.6 / out_of_plane;
      tilt[1] *= 0.6 / out_of_plane;
    }
    cv::Matx33d R;
    cv::Rodrigues(tilt, R);
    // The board's middle on the ray through a random pixel of the left image's central part.
    const cv::Matx33d& K = rig.K[0];
    const double u = rig.size.width * (0.2 + 0.6 * unit(rng));
    const double v = rig.size.height * (0.2 + 0.6 * unit(rng));
    const cv::Vec3d middle((u - K(0, 2)) / K(0, 0) * z, (v - K(1, 2)) / K(1, 1) * z, z);
    const BoardPose pose{tilt, middle - R * cv::Vec3d((w - 1) / 2 * sq, (h - 1) / 2 * sq, 0)};
    bool seen = true;
    for (int eye = 0; eye < 2 && seen; ++eye) {
      cv::Matx33d Re;
      cv::Vec3d te;
      eyePose(rig, eye, pose, Re, te);
      std::vector<cv::Point2f> projected;
      cv::Vec3d rvec;
      cv::Rodrigues(Re, rvec);
      cv::projectPoints(outer, rvec, te, rig.K[eye], rig.D[eye], projected);
      seen = insideWithMargin(projected, rig.size, 4) &&
             insideWithMargin(projectCorners(rig, eye, pose, board), rig.size, 8);
    }
    if (seen) poses.push_back(pose);
  }
  return poses;
}

std::vector<cv::Point2f> projectCorners(const SyntheticRig& rig, int eye, const BoardPose& pose,
                                        const ChessboardSpec& board) {
  cv::Matx33d R;
  cv::Vec3d t, rvec;
  eyePose(rig, eye, pose, R, t);
  cv::Rodrigues(R, rvec);
  std::vector<cv::Point2f> corners;
  cv::projectPoints(board.objectPoints(), rvec, t, rig.K[eye], rig.D[eye], corners);
  return corners;
}

cv::Mat renderBoard(const SyntheticRig& rig, int eye, const BoardPose& pose,
                    const ChessboardSpec& board) {
  cv::Matx33d R;
  cv::Vec3d t;
  eyePose(rig, eye, pose, R, t);
  // Board plane (metres) to pixels, and back.
  const cv::Matx33d H = rig.K[eye] * cv::Matx33d(R(0, 0), R(0, 1), t[0], R(1, 0), R(1, 1), t[1],
                                                 R(2, 0), R(2, 1), t[2]);
  const cv::Matx33d Hi = H.inv();
  const int w = board.inner_corners.width, h = board.inner_corners.height;
  cv::Mat image(rig.size, CV_8UC1);
  constexpr int kSub = 4;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      int sum = 0;
      for (int a = 0; a < kSub; ++a)
        for (int b = 0; b < kSub; ++b) {
          // Pixel centres at integer coordinates (OpenCV's convention).
          const cv::Vec3d q =
              Hi * cv::Vec3d(x - 0.5 + (a + 0.5) / kSub, y - 0.5 + (b + 0.5) / kSub, 1);
          const double cx = q[0] / q[2] / board.square_m, cy = q[1] / q[2] / board.square_m;
          bool black = false;
          if (cx > -1 && cx < w && cy > -1 && cy < h)
            black = (static_cast<int>(std::floor(cx)) + static_cast<int>(std::floor(cy))) % 2 == 0;
          sum += black ? 25 : 230;
        }
      image.at<uchar>(y, x) = static_cast<uchar>(sum / (kSub * kSub));
    }
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.7);
  return image;
}

}  // namespace smart::test
