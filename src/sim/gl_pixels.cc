#include "sim/gl_pixels.h"

namespace smart {

void glRgbToBgr(const unsigned char* rgb, int width, int height, cv::Mat& out) {
  out.create(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y) {
    const unsigned char* src = rgb + static_cast<size_t>(height - 1 - y) * width * 3;
    unsigned char* dst = out.ptr<unsigned char>(y);
    for (int x = 0; x < width; ++x) {
      dst[3 * x] = src[3 * x + 2];
      dst[3 * x + 1] = src[3 * x + 1];
      dst[3 * x + 2] = src[3 * x];
    }
  }
}

}  // namespace smart
