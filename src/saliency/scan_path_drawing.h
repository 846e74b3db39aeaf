// Pictures of the saliency stage for people: the scan path drawn on the image like the paper's
// Fig. 11 (numbered circles joined in order) and maps as 8-bit images at the input's size.
// Input: image, regions, maps; output: CV_8UC3 / CV_8UC1 images.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "saliency/scan_path.h"

namespace smart {

// The image (BGR or grey) with each region's IOR circle, its rank and the path between them.
cv::Mat drawScanPath(const cv::Mat& image, const std::vector<AttendedRegion>& regions);

// A map (CV_32FC1) as 8 bits at size: value * 255 / max(1, map maximum), so [0, 1] maps keep
// their absolute level and only maps beyond 1 are rescaled.
cv::Mat mapToImage8(const cv::Mat& map, cv::Size size);

}  // namespace smart
