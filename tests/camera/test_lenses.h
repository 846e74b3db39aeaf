// The lenses the camera tests share: the 320x240 eye at a 50 degree horizontal field of view
// (fx 343 px) with the typical and harsh presets' nominal distortion, and their worst corners.
#pragma once

#include <cmath>

#include "camera/lens_model.h"
#include "core/pinhole_camera.h"

namespace smart::camera_test {

inline PinholeCamera nominalEye() {
  return PinholeCamera::fromHorizontalFov(50.0 * M_PI / 180.0, 320, 240);
}

inline LensModel typicalLens() {
  LensModel lens;
  lens.pinhole = nominalEye();
  lens.distortion = {-0.25, 0.06, 0, 0.001, 0.001};
  return lens;
}

inline LensModel harshLens() {
  LensModel lens;
  lens.pinhole = nominalEye();
  lens.distortion = {-0.45, 0.15, 0, 0.002, 0.002};
  return lens;
}

// The harsh preset's most folding draw: strongest k1, weakest k2 (spread 0.15), shortest focal
// length (-4 %), principal point 8 px off in both axes, tangential terms doubled.
inline LensModel harshWorstLens() {
  LensModel lens = harshLens();
  lens.pinhole.fx *= 0.96;
  lens.pinhole.fy *= 0.96;
  lens.pinhole.cx += 8;
  lens.pinhole.cy += 8;
  lens.distortion = {-0.45 * 1.15, 0.15 * 0.85, 0, 0.004, 0.004};
  return lens;
}

}  // namespace smart::camera_test
