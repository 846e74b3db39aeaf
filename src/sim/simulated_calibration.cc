#include "sim/simulated_calibration.h"

#include <algorithm>
#include <cstdio>
#include <random>

#include "core/error.h"
#include "core/image_io.h"
#include "sim/calibration_board.h"
#include "sim/egl_context.h"
#include "sim/mujoco_head.h"
#include "sim/simulated_cameras.h"

namespace smart {
namespace {

// The board's views are still and untimed: rendered with 4x multisampling, their edges as a
// camera integrates them (a single sample leaves staircases that cost 0.25 px of corner RMS).
constexpr int kCalibrationMultisamples = 4;

// OpenCV may find a board's corners starting from either end; both eyes must list them in the
// same order for a stereo view.
void matchCornerOrder(const std::vector<cv::Point2f>& left, std::vector<cv::Point2f>& right) {
  const cv::Point2f dl = left.back() - left.front(), dr = right.back() - right.front();
  if (dl.dot(dr) < 0) std::reverse(right.begin(), right.end());
}

}  // namespace

SimulatedCalibrationViews renderCalibrationViews(const SimulatedCalibrationOptions& o,
                                                 const std::function<void(int, int)>& progress) {
  require(o.views > 0, "calibrate: --views must be positive");
  const BoardGeometry geometry = boardGeometry(o.board);
  const SceneWithBoard scene(o.scene, geometry);
  MujocoHead head(scene.file());
  head.setBaseline(o.baseline_m);
  head.setPose(JointVector::Zero());
  sharedEglContext().makeCurrent();
  SimulatedCameras cameras(head, o.width, o.height, o.camera, kCalibrationMultisamples);

  SimulatedCalibrationViews out;
  out.kinematics = HeadKinematics(head.geometry());
  if (cameras.truth()) out.truth = *cameras.truth();
  out.stereo.image_size = cv::Size(o.width, o.height);
  StereoFrame frame;
  int written = 0;
  // One view: the board where it is, rendered as the cameras deliver it (no frame in flight).
  auto shoot = [&](std::vector<cv::Point2f>& left, std::vector<cv::Point2f>& right) {
    cameras.flush();
    cameras.grab(frame, kRenderColor);
    if (!o.image_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "%02d.png", written++);
      writePngAtomically(o.image_dir / ("left" + std::string(name)), frame.left.color);
      writePngAtomically(o.image_dir / ("right" + std::string(name)), frame.right.color);
    }
    const auto l = findChessboard(frame.left.color, o.board);
    const auto r = findChessboard(frame.right.color, o.board);
    if (!l || !r) return false;
    left = *l;
    right = *r;
    matchCornerOrder(left, right);
    return true;
  };

  // Stereo views: the eyes verged on a point straight ahead (fixed for every view, as on a real
  // head: R and T are those of these encoder angles), the board in front of the scene at random
  // distances around it, places and angles, so that its corners cover the image and its tilt
  // the focal length.
  head.setPose(eyesVergedOn(
      out.kinematics, cyclopeanEye(out.kinematics) + Eigen::Vector3d(o.stereo_vergence_m, 0, 0)));
  std::mt19937_64 rng(o.seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
  };
  // The cyclopean eye: between the eyes, looking straight ahead (the pose's mean orientation).
  Eigen::Isometry3d ahead = head.cameraPose(Eye::Left);
  const Eigen::Vector3d mid =
      0.5 * (ahead.translation() + head.cameraPose(Eye::Right).translation());
  ahead.linear() = Eigen::Quaterniond(ahead.linear())
                       .slerp(0.5, Eigen::Quaterniond(head.cameraPose(Eye::Right).linear()))
                       .toRotationMatrix();
  const PinholeCamera& nominal = cameras.nominal();
  for (int attempt = 0; attempt < 4 * o.views && out.stereo.left.size() < size_t(o.views);
       ++attempt) {
    const double d = uniform(0.7, 1.3) * o.stereo_vergence_m;
    const Eigen::Vector3d ray =
        nominal.ray(uniform(0.2, 0.8) * o.width, uniform(0.2, 0.8) * o.height).normalized();
    const Eigen::Vector3d centre = mid + d * (ahead.linear() * ray);
    placeBoard(head, boardFacing(geometry, centre, mid, uniform(-0.6, 0.6), uniform(-0.5, 0.5),
                                 uniform(-0.35, 0.35)));
    ++out.stereo.offered;
    std::vector<cv::Point2f> l, r;
    if (shoot(l, r)) {
      out.stereo.addColours(frame.left.color, frame.right.color, l, r, o.board);
      out.stereo.left.push_back(std::move(l));
      out.stereo.right.push_back(std::move(r));
      if (progress) progress(static_cast<int>(out.stereo.left.size()), o.views);
    } else {
      out.stereo.skipped.push_back("view " + std::to_string(attempt) +
                                   ": the board is not seen whole by both eyes");
    }
  }

  if (o.head) {
    // Head views: the board square to the head on its midline at each distance, at the eyes'
    // height, both eyes verging on its centre by the kinematics taken at the encoders' word.
    const Eigen::Isometry3d world_T_base = head.worldTbase();
    const Eigen::Vector3d mid_base = cyclopeanEye(out.kinematics);
    for (double d : o.head_distances_m) {
      const Eigen::Vector3d centre_base = mid_base + Eigen::Vector3d(d, 0, 0);
      const Eigen::Isometry3d world_T_board =
          boardFacing(geometry, world_T_base * centre_base, world_T_base * mid_base, 0, 0, 0);
      const JointVector q = eyesVergedOn(out.kinematics, centre_base);
      head.setPose(q);
      placeBoard(head, world_T_board);
      HeadCalibrationView view;
      view.base_T_board = world_T_base.inverse() * world_T_board;
      view.encoder_angles = q;
      if (shoot(view.corners[0], view.corners[1])) out.head.push_back(std::move(view));
    }
  }
  return out;
}

}  // namespace smart
