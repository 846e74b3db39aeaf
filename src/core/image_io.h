// PNG output that never leaves a half-written file: encode in memory, write beside the target,
// rename. Also the project's data paths (models/, scenes/) as the build saw them.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

namespace smart {

// 8-bit (1 or 3 channels, BGR) or 16-bit single-channel images.
void writePngAtomically(const std::filesystem::path& path, const cv::Mat& image);

// Reads an image as 8-bit BGR; throws SmartError naming the file when it is missing, unreadable
// or smaller than min_side pixels on a side.
cv::Mat readColorImage(const std::filesystem::path& path, int min_side = 1);

// The folder holding models/ and scenes/: $SMART_HOME if set, else the source tree it was built
// from.
std::filesystem::path projectDataDir();
std::filesystem::path headModelFile();

}  // namespace smart
