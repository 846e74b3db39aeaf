#include "calibration/head_calibration.h"

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "core/error.h"

namespace smart {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

struct MeanAndSpread {
  double mean = 0, spread = 0;
};

MeanAndSpread meanAndSpread(const std::vector<double>& v) {
  MeanAndSpread m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (double x : v) m.spread += (x - m.mean) * (x - m.mean);
  m.spread = v.size() > 1 ? std::sqrt(m.spread / static_cast<double>(v.size() - 1)) : 0.0;
  return m;
}

}  // namespace

HeadCalibrationResult calibrateHead(const StereoCalibration& c, const HeadKinematics& kinematics,
                                    const ChessboardSpec& board,
                                    const std::vector<HeadCalibrationView>& views) {
  require(views.size() >= 2, "head calibration: " + std::to_string(views.size()) +
                                 " views of the board, at least 2 are needed");
  const std::vector<cv::Point3f> object = board.objectPoints();
  // The board's centre in its own frame (its corners' mean).
  cv::Point3d centre_obj(0, 0, 0);
  for (const cv::Point3f& p : object) centre_obj += cv::Point3d(p.x, p.y, p.z);
  centre_obj *= 1.0 / static_cast<double>(object.size());
  const Eigen::Vector3d centre_board(centre_obj.x, centre_obj.y, centre_obj.z);

  HeadCalibrationResult result;
  result.views = static_cast<int>(views.size());
  for (int e = 0; e < 2; ++e) {
    const Eye eye = static_cast<Eye>(e);
    const cv::Matx33d& K = e == 0 ? c.K_left : c.K_right;
    const cv::Mat& D = e == 0 ? c.D_left : c.D_right;
    std::vector<double> pan, pitch;
    for (size_t i = 0; i < views.size(); ++i) {
      const HeadCalibrationView& v = views[i];
      require(v.corners[e].size() == object.size(),
              "head calibration: view " + std::to_string(i) + " has " +
                  std::to_string(v.corners[e].size()) + " corners in the " +
                  std::string(kEyeNames[e]) + " eye, the board has " +
                  std::to_string(object.size()));
      cv::Mat rvec, tvec;
      cv::solvePnP(object, v.corners[e], K, D, rvec, tvec, false, cv::SOLVEPNP_ITERATIVE);
      cv::Matx33d r;
      cv::Rodrigues(rvec, r);
      const cv::Vec3d seen = r * cv::Vec3d(centre_obj.x, centre_obj.y, centre_obj.z) +
                             cv::Vec3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
      // Where the kinematics, taking the encoders at their word, put the board's centre.
      const Eigen::Vector3d expected =
          kinematics.baseTcamera(eye, v.encoder_angles).inverse() * (v.base_T_board * centre_board);
      // A camera turned left by the zero offset sees the board further right (x grows); one
      // pitched down sees it higher (y falls).
      pan.push_back(std::atan2(seen[0], seen[2]) - std::atan2(expected.x(), expected.z()));
      pitch.push_back(std::atan2(expected.y(), expected.z()) - std::atan2(seen[1], seen[2]));
    }
    const MeanAndSpread p = meanAndSpread(pan), t = meanAndSpread(pitch);
    result.zero_offset_deg[e] = kDegPerRad * p.mean;
    result.zero_offset_spread_deg[e] = kDegPerRad * p.spread;
    result.pitch_offset_deg[e] = kDegPerRad * t.mean;
    result.pitch_offset_spread_deg[e] = kDegPerRad * t.spread;
  }
  return result;
}

JointVector eyesVergedOn(const HeadKinematics& k, const Eigen::Vector3d& point) {
  const JointVector zero = JointVector::Zero();
  JointVector q = zero;
  for (Eye e : {Eye::Left, Eye::Right}) {
    const Eigen::Vector3d eye = k.baseTcamera(e, zero).translation();
    q[eyePanJoint(e)] = std::atan2(point.y() - eye.y(), point.x() - eye.x());
  }
  return q;
}

Eigen::Vector3d cyclopeanEye(const HeadKinematics& k) {
  const JointVector zero = JointVector::Zero();
  return 0.5 * (k.baseTcamera(Eye::Left, zero).translation() +
                k.baseTcamera(Eye::Right, zero).translation());
}

}  // namespace smart
