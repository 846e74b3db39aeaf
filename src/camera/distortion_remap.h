// DistortionRemap: resamples a wide ideal-pinhole render into the image a distorted lens sees:
// a WideRender (what to ask the renderer for) in, the lens-sized colour, depth or label image out.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "camera/lens_model.h"
#include "core/pinhole_camera.h"

namespace smart {

// The ideal pinhole render the distorted image is resampled from, on the lens's optical axis.
struct WideRender {
  PinholeCamera camera;  // square pixels (fx == fy), cx = width/2, cy = height/2 exactly
  double fovy_rad = 0;   // MuJoCo's vertical field of view for that render: 2 atan(height/2 / fy)
};

class DistortionRemap {
 public:
  // The wide render covers every ideal ray the distorted image needs (+2 px margin), its focal
  // length is max(fx, fy) of the lens (the centre is never upsampled), width/height even.
  // Throws SmartError naming both sizes when it exceeds max_width x max_height (the renderer's
  // offscreen buffer). Maps are computed once: fixed point (CV_16SC2 + CV_16UC1) for bilinear,
  // a rounded CV_16SC2 map for nearest.
  DistortionRemap(const LensModel& lens, int max_width, int max_height);
  // Through a given wide render (one both eyes share: one renderer, one size); SmartError when
  // it does not cover the lens's image border.
  DistortionRemap(const LensModel& lens, const WideRender& wide);

  const WideRender& wide() const { return wide_; }
  const LensModel& lens() const { return lens_; }

  // Bilinear: wide_bgr (wide size, CV_8UC3) -> out (lens size, CV_8UC3, reused via create()).
  void remapColor(const cv::Mat& wide_bgr, cv::Mat& out) const;
  // Nearest (no values invented between objects): depth CV_32F or segmentation CV_16U.
  void remapNearest(const cv::Mat& wide, cv::Mat& out) const;
  // Distorted pixel -> wide-render pixel, both continuous convention (exact, not from the map).
  Eigen::Vector2d widePixelOf(double u, double v) const;

 private:
  void computeMaps();
  void requireWideInput(const cv::Mat& wide, const char* what) const;

  LensModel lens_;
  WideRender wide_;
  cv::Mat map_fixed_xy_;    // CV_16SC2: integer wide pixel (OpenCV convention)
  cv::Mat map_fixed_frac_;  // CV_16UC1: the 1/32-pixel bilinear table index
  cv::Mat map_nearest_;     // CV_16SC2: rounded wide pixel
};

}  // namespace smart
