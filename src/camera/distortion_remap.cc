#include "camera/distortion_remap.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace smart {
namespace {

constexpr double kWideMarginPx = 2.0;

std::string remapSize(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// Calls at(u, v) on the image border every quarter pixel: where the extreme rays lie (the
// unfolded map takes the border to the boundary of the ray region).
template <class F>
void forEachBorderPoint(const PinholeCamera& c, F&& at) {
  for (double u = 0; u <= c.width; u += 0.25) {
    at(u, 0.0);
    at(u, static_cast<double>(c.height));
  }
  for (double v = 0; v <= c.height; v += 0.25) {
    at(0.0, v);
    at(static_cast<double>(c.width), v);
  }
}

}  // namespace

DistortionRemap::DistortionRemap(const LensModel& lens, int max_width, int max_height)
    : lens_(lens) {
  const PinholeCamera& c = lens_.pinhole;
  require(c.width > 0 && c.height > 0 && c.fx > 0 && c.fy > 0,
          "DistortionRemap: the lens needs a positive size and focal length, got " +
              remapSize(c.width, c.height));
  requireUnfolded(lens_, "DistortionRemap lens");

  double max_x = 0, max_y = 0;
  forEachBorderPoint(c, [&](double u, double v) {
    const Eigen::Vector3d r = lens_.ray(u, v);
    max_x = std::max(max_x, std::abs(r.x()));
    max_y = std::max(max_y, std::abs(r.y()));
  });
  const double f = std::max(c.fx, c.fy);
  const int half_w = static_cast<int>(std::ceil(f * max_x + kWideMarginPx));
  const int half_h = static_cast<int>(std::ceil(f * max_y + kWideMarginPx));
  const int wide_w = 2 * half_w, wide_h = 2 * half_h;
  if (wide_w > max_width || wide_h > max_height) {
    throw SmartError("DistortionRemap: the wide render this lens needs, " +
                     remapSize(wide_w, wide_h) + ", exceeds the offscreen buffer " +
                     remapSize(max_width, max_height) +
                     "; expected a larger buffer or a lens with less distortion or field of view");
  }
  wide_.camera.width = wide_w;
  wide_.camera.height = wide_h;
  wide_.camera.fx = wide_.camera.fy = f;
  wide_.camera.cx = 0.5 * wide_w;
  wide_.camera.cy = 0.5 * wide_h;
  wide_.fovy_rad = 2.0 * std::atan(0.5 * wide_h / f);
  computeMaps();
}

DistortionRemap::DistortionRemap(const LensModel& lens, const WideRender& wide)
    : lens_(lens), wide_(wide) {
  requireUnfolded(lens_, "DistortionRemap lens");
  const PinholeCamera& c = lens_.pinhole;
  // Every border ray of the lens must land inside the given render.
  forEachBorderPoint(c, [&](double u, double v) {
    const Eigen::Vector2d w = widePixelOf(u, v);
    require(w.x() >= 0 && w.y() >= 0 && w.x() <= wide_.camera.width && w.y() <= wide_.camera.height,
            "DistortionRemap: the wide render " +
                remapSize(wide_.camera.width, wide_.camera.height) +
                " does not cover this lens's image border");
  });
  computeMaps();
}

void DistortionRemap::computeMaps() {
  const PinholeCamera& c = lens_.pinhole;
  // Each distorted pixel centre's wide pixel, in OpenCV's convention (integer centres).
  cv::Mat map_x(c.height, c.width, CV_32F), map_y(c.height, c.width, CV_32F);
  for (int i = 0; i < c.height; ++i) {
    float* mx = map_x.ptr<float>(i);
    float* my = map_y.ptr<float>(i);
    for (int j = 0; j < c.width; ++j) {
      const Eigen::Vector2d w = widePixelOf(j + 0.5, i + 0.5);
      mx[j] = static_cast<float>(w.x() - 0.5);
      my[j] = static_cast<float>(w.y() - 0.5);
    }
  }
  cv::convertMaps(map_x, map_y, map_fixed_xy_, map_fixed_frac_, CV_16SC2, false);
  cv::Mat unused;
  cv::convertMaps(map_x, map_y, map_nearest_, unused, CV_16SC2, true);
}

Eigen::Vector2d DistortionRemap::widePixelOf(double u, double v) const {
  const Eigen::Vector3d r = lens_.ray(u, v);
  return {wide_.camera.cx + wide_.camera.fx * r.x(), wide_.camera.cy + wide_.camera.fy * r.y()};
}

void DistortionRemap::requireWideInput(const cv::Mat& wide, const char* what) const {
  if (wide.cols != wide_.camera.width || wide.rows != wide_.camera.height) {
    throw SmartError(std::string("DistortionRemap::") + what + ": the wide image must be " +
                     remapSize(wide_.camera.width, wide_.camera.height) + ", got " +
                     remapSize(wide.cols, wide.rows));
  }
}

void DistortionRemap::remapColor(const cv::Mat& wide_bgr, cv::Mat& out) const {
  requireWideInput(wide_bgr, "remapColor");
  require(wide_bgr.type() == CV_8UC3,
          "DistortionRemap::remapColor: the wide image must be "
          "CV_8UC3 (BGR), got type " +
              std::to_string(wide_bgr.type()));
  require(wide_bgr.data != out.data, "DistortionRemap::remapColor: out must not be the input");
  cv::remap(wide_bgr, out, map_fixed_xy_, map_fixed_frac_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

void DistortionRemap::remapNearest(const cv::Mat& wide, cv::Mat& out) const {
  requireWideInput(wide, "remapNearest");
  require(wide.type() == CV_32F || wide.type() == CV_16U,
          "DistortionRemap::remapNearest: the wide image must be CV_32F (depth) or CV_16U "
          "(segmentation), got type " +
              std::to_string(wide.type()));
  require(wide.data != out.data, "DistortionRemap::remapNearest: out must not be the input");
  cv::remap(wide, out, map_nearest_, cv::noArray(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
}

}  // namespace smart
