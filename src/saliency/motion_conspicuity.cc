#include "saliency/motion_conspicuity.h"

#include <Eigen/Dense>
#include <algorithm>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/error.h"

namespace smart {
namespace {

// The pinhole camera c at the map scale: pyrDown twice maps input pixel centre 4i + 1.5 to i.
Eigen::Matrix3d mapIntrinsics(const PinholeCamera& c, cv::Size map) {
  const double sx = double(map.width) / c.width, sy = double(map.height) / c.height;
  Eigen::Matrix3d k;
  k << c.fx * sx, 0, (c.cx + 0.5) * sx - 0.5, 0, c.fy * sy, (c.cy + 0.5) * sy - 0.5, 0, 0, 1;
  return k;
}

}  // namespace

MotionConspicuity::MotionConspicuity(const MotionParams& params) : params_(params) {
  require(params.baseline_s > 0 && params.max_age_s >= 2 * params.baseline_s,
          "saliency.motion: baseline_s must be > 0 and max_age_s >= 2 baseline_s, got " +
              std::to_string(params.baseline_s) + " and " + std::to_string(params.max_age_s));
  require(params.weight >= 0 && params.min_difference >= 0 && params.registration_px >= 0 &&
              params.max_translation_m >= 0 && params.full_difference > 0,
          "saliency.motion: weight, min_difference, registration_px and max_translation_m must "
          "be >= 0 and full_difference > 0");
}

void MotionConspicuity::clear() {
  newest_ = -1;
  count_ = 0;
}

void MotionConspicuity::addFrame(const cv::Mat& image, const Eigen::Isometry3d& base_T_camera,
                                 const PinholeCamera& camera, double time, bool sharp) {
  require(!image.empty() && (image.type() == CV_8UC3 || image.type() == CV_8UC1) &&
              image.cols >= kMinSaliencyImageSide && image.rows >= kMinSaliencyImageSide,
          "motion map: the image must be 8-bit BGR or grey of at least 16 pixels a side");
  require(camera.width == image.cols && camera.height == image.rows,
          "motion map: the camera is " + std::to_string(camera.width) + "x" +
              std::to_string(camera.height) + " but its image " + std::to_string(image.cols) + "x" +
              std::to_string(image.rows));
  // An older frame than the newest (a clock that went back: a new run) starts over.
  if (newest_ >= 0 && time < frames_[newest_].time) clear();
  newest_ = (newest_ + 1) % kMotionFrames;
  count_ = std::min(count_ + 1, kMotionFrames);
  Frame& f = frames_[newest_];
  cv::pyrDown(image, level1_, cv::Size((image.cols + 1) / 2, (image.rows + 1) / 2));
  cv::pyrDown(level1_, level2_, cv::Size((level1_.cols + 1) / 2, (level1_.rows + 1) / 2));
  if (level2_.channels() == 3) {
    cv::cvtColor(level2_, f.intensity, cv::COLOR_BGR2GRAY);
  } else {
    level2_.copyTo(f.intensity);
  }
  f.base_T_camera = base_T_camera;
  f.camera = camera;
  f.time = time;
  f.sharp = sharp;
}

const MotionConspicuity::Frame* MotionConspicuity::referenceOlderThan(double age_s) const {
  const Frame& now = frames_[newest_];
  for (int k = 1; k < count_; ++k) {
    const Frame& f = frames_[(newest_ - k + kMotionFrames) % kMotionFrames];
    const double age = now.time - f.time;
    if (age > params_.max_age_s + 1e-9) break;
    if (f.sharp && age >= age_s - 1e-9 && f.intensity.size() == now.intensity.size() &&
        f.camera.width == now.camera.width && f.camera.height == now.camera.height &&
        (f.base_T_camera.translation() - now.base_T_camera.translation()).norm() <=
            params_.max_translation_m)
      return &f;
  }
  return nullptr;
}

void MotionConspicuity::changeSince(const Frame& ref, cv::Mat& change) {
  const Frame& now = frames_[newest_];
  const cv::Size map = now.intensity.size();
  // A direction d_ref in the reference camera is base_R_ref d_ref in the base and
  // now_R_base base_R_ref d_ref in the current camera: the rotation's homography.
  const Eigen::Matrix3d h = mapIntrinsics(now.camera, map) *
                            now.base_T_camera.linear().transpose() * ref.base_T_camera.linear() *
                            mapIntrinsics(ref.camera, map).inverse();
  cv::Matx33d hm;
  cv::eigen2cv(h, hm);
  ref.intensity.convertTo(reference_, CV_32F, 1.0 / 255);
  cv::warpPerspective(reference_, warped_, hm, map, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  change.create(map, CV_32FC1);
  const float floor = static_cast<float>(params_.min_difference);
  const float slack = static_cast<float>(params_.registration_px);
  // The smaller of both images' intensity gradients (per map pixel, |d/dx| + |d/dy|): a change
  // up to registration_px times it is what a misregistration that small leaves at an edge both
  // images have; where only one has it (an edge that moved) nothing is taken off.
  cv::Sobel(warped_, warped_x_, CV_32F, 1, 0, 3, 1.0 / 8);
  cv::Sobel(warped_, warped_y_, CV_32F, 0, 1, 3, 1.0 / 8);
  // A pixel on either image's outermost kBorderPx pixels (which pyrDown made of reflected
  // pixels, and bilinear interpolation blends with the border) or whose ray was outside the
  // reference's view has no change.
  const Eigen::Matrix3d back = h.inverse();
  constexpr double kBorderPx = 2;
  const double max_x = map.width - 1.0 - kBorderPx, max_y = map.height - 1.0 - kBorderPx;
  for (int y = 0; y < map.height; ++y) {
    const float* w = warped_.ptr<float>(y);
    const float* c = current_.ptr<float>(y);
    float* d = change.ptr<float>(y);
    const float* gx = gradient_x_.ptr<float>(y);
    const float* gy = gradient_y_.ptr<float>(y);
    const float* wx = warped_x_.ptr<float>(y);
    const float* wy = warped_y_.ptr<float>(y);
    for (int x = 0; x < map.width; ++x) {
      const float edge =
          std::min(std::abs(gx[x]) + std::abs(gy[x]), std::abs(wx[x]) + std::abs(wy[x]));
      const Eigen::Vector3d r = back * Eigen::Vector3d(x, y, 1.0);
      const double rx = r.x() / r.z(), ry = r.y() / r.z();
      const bool inside = x >= kBorderPx && y >= kBorderPx && x <= max_x && y <= max_y &&
                          r.z() > 0 && rx >= kBorderPx && ry >= kBorderPx && rx <= max_x &&
                          ry <= max_y;
      d[x] = inside ? std::max(0.f, std::abs(c[x] - w[x]) - floor - slack * edge) : 0.f;
    }
  }
}

double MotionConspicuity::compute(cv::Mat& out) {
  compared_ = false;
  if (newest_ < 0) {
    out.release();
    return 0;
  }
  const Frame& now = frames_[newest_];
  out.create(now.intensity.size(), CV_32FC1);
  out.setTo(0);
  if (!now.sharp) return 0;
  // Two references, the newest sharp frames at least one and two baselines old: what changed
  // since both is where something is now; what changed since only one is where it was
  // (the double difference), and a moving object's place is what the search must find.
  const Frame* recent = referenceOlderThan(params_.baseline_s);
  const Frame* older = referenceOlderThan(2 * params_.baseline_s);
  if (!recent || !older || recent == older) return 0;
  compared_ = true;
  now.intensity.convertTo(current_, CV_32F, 1.0 / 255);
  cv::Sobel(current_, gradient_x_, CV_32F, 1, 0, 3, 1.0 / 8);
  cv::Sobel(current_, gradient_y_, CV_32F, 0, 1, 3, 1.0 / 8);
  changeSince(*recent, difference_);
  changeSince(*older, older_change_);
  cv::min(difference_, older_change_, difference_);
  double strongest_change = 0;
  cv::minMaxLoc(difference_, nullptr, &strongest_change);
  const float strongest = static_cast<float>(strongest_change);  // the change map's precision
  if (strongest <= 0) return 0;
  // Itti's flicker channel: the sum over (c, s) of N(|F(c) - F(s)|), F the change's pyramid.
  pyramid_.build(difference_, kCoarsestSurround - kMapLevel + 1);
  csdn_.addAcrossScales([&](int level) -> const cv::Mat& { return pyramid_[level - kMapLevel]; },
                        csd_, out);
  // The sum is scaled to a maximum of 1, not N(.)'d again: a moving object's leading and
  // trailing edges are two peaks of about one height, which N(.) would take for clutter.
  double peak = 0;
  cv::minMaxLoc(out, nullptr, &peak);
  if (peak < kFlatMapMaximum) {
    out.setTo(0);
    return strongest;
  }
  out.convertTo(out, CV_32F, std::min(1.0, strongest / params_.full_difference) / peak);
  return strongest;
}

}  // namespace smart
