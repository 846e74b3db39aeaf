// OpenGL pixels as OpenCV images: glReadPixels/mjr_readPixels rows are bottom-up RGB; OpenCV's
// are top row first, BGR.
#pragma once

#include <opencv2/core.hpp>

namespace smart {

// rgb: width * height * 3 bytes, bottom row first. out: CV_8UC3 BGR, top row first (reused).
void glRgbToBgr(const unsigned char* rgb, int width, int height, cv::Mat& out);

}  // namespace smart
