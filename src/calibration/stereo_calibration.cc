#include "calibration/stereo_calibration.h"

#include <cmath>
#include <ctime>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace smart {
namespace {

// OpenCV's distortion vector as this library keeps it: 1x5 CV_64F, k1 k2 p1 p2 k3.
cv::Mat fiveCoefficients(const cv::Mat& d) {
  cv::Mat out = cv::Mat::zeros(1, 5, CV_64F);
  cv::Mat flat = d.reshape(1, 1);
  for (int i = 0; i < std::min(5, flat.cols); ++i) out.at<double>(0, i) = flat.at<double>(0, i);
  return out;
}

void requireBoardViews(const BoardViews& views, const ChessboardSpec& board) {
  require(views.image_size.width > 0 && views.image_size.height > 0,
          "calibration: the views have no image size");
  require(views.left.size() == views.right.size(),
          "calibration: " + std::to_string(views.left.size()) + " left views but " +
              std::to_string(views.right.size()) + " right views");
  const size_t corners = board.inner_corners.area();
  for (size_t i = 0; i < views.left.size(); ++i)
    require(views.left[i].size() == corners && views.right[i].size() == corners,
            "calibration: view " + std::to_string(i + 1) + " has " +
                std::to_string(views.left[i].size()) + " and " +
                std::to_string(views.right[i].size()) + " corners, the " + board.text() +
                " board has " + std::to_string(corners));
}

}  // namespace

StereoCalibration calibrateStereo(const BoardViews& views, const ChessboardSpec& board,
                                  const StereoCalibrationOptions& options,
                                  StereoCalibrationReport* report) {
  requireBoardViews(views, board);
  const int usable = static_cast<int>(views.left.size());
  const int offered = std::max(views.offered, usable);
  require(usable > 0, "calibration: the " + board.text() + " board was found in both images of " +
                          "none of the " + std::to_string(offered) + " pairs offered");
  require(usable >= options.min_views,
          "calibration: only " + std::to_string(usable) + " of " + std::to_string(offered) +
              " pairs are usable (the board in both images); at least " +
              std::to_string(options.min_views) + " are needed (--min-views)");

  const std::vector<std::vector<cv::Point3f>> object(usable, board.objectPoints());
  int flags = 0;
  if (options.fix_k3) flags |= cv::CALIB_FIX_K3;
  if (options.zero_tangent) flags |= cv::CALIB_ZERO_TANGENT_DIST;

  // Each camera alone first: stereoCalibrate's joint optimisation starts from these.
  cv::Mat K[2], D[2], R, T, E, F, per_view;
  double mono_rms[2], rms = 0;
  const std::vector<std::vector<cv::Point2f>>* points[2] = {&views.left, &views.right};
  try {
    for (int e = 0; e < 2; ++e) {
      std::vector<cv::Mat> rvecs, tvecs;
      mono_rms[e] = cv::calibrateCamera(object, *points[e], views.image_size, K[e], D[e], rvecs,
                                        tvecs, flags);
    }
    rms = cv::stereoCalibrate(
        object, views.left, views.right, K[0], D[0], K[1], D[1], views.image_size, R, T, E, F,
        per_view, flags | cv::CALIB_USE_INTRINSIC_GUESS,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-7));
  } catch (const cv::Exception& e) {
    throw SmartError("calibration: OpenCV refused the " + std::to_string(usable) +
                     " views: " + e.err);
  }

  StereoCalibration c;
  c.image_width = views.image_size.width;
  c.image_height = views.image_size.height;
  c.K_left = cv::Matx33d(K[0]);
  c.K_right = cv::Matx33d(K[1]);
  c.D_left = fiveCoefficients(D[0]);
  c.D_right = fiveCoefficients(D[1]);
  c.R = cv::Matx33d(R);
  c.T = cv::Vec3d(T.reshape(1, 3));
  c.rms_px = rms;
  c.views = usable;
  if (views.colour_views > 0) {
    for (int ch = 0; ch < 3; ++ch) {
      const double n = views.colour_views;
      const double wl = views.white_sum[0][ch] / n, bl = views.black_sum[0][ch] / n;
      const double wr = views.white_sum[1][ch] / n, br = views.black_sum[1][ch] / n;
      if (wr - br < 1) continue;  // no contrast in that channel: nothing to say
      c.right_gain[ch] = (wl - bl) / (wr - br);
      c.right_offset[ch] = wl - c.right_gain[ch] * wr;
    }
  }
  require(std::isfinite(rms) && cv::checkRange(K[0]) && cv::checkRange(K[1]) &&
              cv::checkRange(D[0]) && cv::checkRange(D[1]) && cv::checkRange(R) &&
              cv::checkRange(T) && c.baseline() > 0,
          "calibration: the optimisation diverged (non-finite parameters); check the views");
  if (report) {
    report->mono_rms_px[0] = mono_rms[0];
    report->mono_rms_px[1] = mono_rms[1];
    report->per_view_rms_px.clear();
    for (int i = 0; i < per_view.rows; ++i)
      report->per_view_rms_px.emplace_back(per_view.at<double>(i, 0), per_view.at<double>(i, 1));
  }
  return c;
}

std::string utcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

void BoardViews::addColours(const cv::Mat& left_bgr, const cv::Mat& right_bgr,
                            const std::vector<cv::Point2f>& left,
                            const std::vector<cv::Point2f>& right, const ChessboardSpec& board) {
  if (left_bgr.type() != CV_8UC3 || right_bgr.type() != CV_8UC3) return;  // grey images: no colour
  const BoardColours l = boardColours(left_bgr, left, board),
                     r = boardColours(right_bgr, right, board);
  white_sum[0] += l.white;
  black_sum[0] += l.black;
  white_sum[1] += r.white;
  black_sum[1] += r.black;
  ++colour_views;
}

StereoCalibration calibrationOfTruth(const CameraPairTruth& t, double baseline_m) {
  StereoCalibration c;
  c.image_width = t.eye[0].lens.pinhole.width;
  c.image_height = t.eye[0].lens.pinhole.height;
  c.K_left = t.eye[0].lens.opencvK();
  c.K_right = t.eye[1].lens.opencvK();
  c.D_left = t.eye[0].lens.opencvD();
  c.D_right = t.eye[1].lens.opencvD();
  c.R = cv::Matx33d::eye();
  c.T = cv::Vec3d(-baseline_m, 0, 0);
  c.source = "the true parameters of a simulated pair (" + t.preset + ", seed " +
             std::to_string(t.seed) + ")";
  for (int ch = 0; ch < 3; ++ch) {
    const SensorParams& l = t.eye[0].sensor;
    const SensorParams& r = t.eye[1].sensor;
    c.right_gain[ch] =
        (l.exposure_gain * l.white_balance_bgr[ch]) / (r.exposure_gain * r.white_balance_bgr[ch]);
  }
  c.has_head = true;
  for (int e = 0; e < 2; ++e) {
    c.zero_offset_deg[e] = t.eye[e].zero_offset_rad * 180 / M_PI;
    c.pitch_offset_deg[e] = t.eye[e].pitch_offset_rad * 180 / M_PI;
  }
  return c;
}

RectifiedPair rectifyPhotographPair(const StereoCalibration& c, cv::Mat& left, cv::Mat& right) {
  cv::Mat r1, r2, p1, p2, q;
  cv::stereoRectify(c.K_left, c.D_left, c.K_right, c.D_right, left.size(), c.R, c.T, r1, r2, p1, p2,
                    q, cv::CALIB_ZERO_DISPARITY, 0);
  cv::Mat m1, m2;
  cv::initUndistortRectifyMap(c.K_left, c.D_left, r1, p1, left.size(), CV_16SC2, m1, m2);
  cv::remap(cv::Mat(left), left, m1, m2, cv::INTER_LINEAR);
  cv::initUndistortRectifyMap(c.K_right, c.D_right, r2, p2, left.size(), CV_16SC2, m1, m2);
  cv::remap(cv::Mat(right), right, m1, m2, cv::INTER_LINEAR);
  return {c.baseline(), 2 * std::atan(0.5 * left.cols / p1.at<double>(0, 0)) * 180 / M_PI};
}

}  // namespace smart
