// Test support: the simulated eye's camera (50 degree horizontal field of view, 320x240).
#pragma once

#include <cmath>

#include "core/pinhole_camera.h"

namespace smart::test {

inline PinholeCamera camera320() {
  return PinholeCamera::fromHorizontalFov(50 * M_PI / 180, 320, 240);
}

}  // namespace smart::test
