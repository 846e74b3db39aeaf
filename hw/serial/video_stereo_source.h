// The real head's cameras as a StereoSource: two OpenCV video devices (the 1394 cameras), grabbed
// together and scaled to the image size. In: "LEFT,RIGHT" device indices or paths, a size.
// Out: colour frames (no depth, no segmentation: real cameras know neither).
#pragma once

#include <memory>
#include <string>

#include "head/head_defaults.h"
#include "head/stereo_source.h"

namespace smart {

struct VideoCameraOptions {
  std::string devices;  // "LEFT,RIGHT" video device indices or paths
  int width = kDefaultImageWidth, height = kDefaultImageHeight;
};

// Throws SmartError naming the device that does not open or a malformed device list.
std::unique_ptr<StereoSource> makeVideoStereoSource(const VideoCameraOptions& options);

}  // namespace smart
