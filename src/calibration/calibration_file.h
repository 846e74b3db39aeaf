// The stereo calibration file: OpenCV FileStorage YAML that OpenCV users can read as is. In: a
// StereoCalibration (write) or a file (read, validated field by field). Out: the file, or the
// calibration, or a SmartError naming the file and the field.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <opencv2/core/persistence.hpp>

#include "calibration/stereo_calibration.h"

namespace smart {

// Keys image_width, image_height, K_left, D_left, K_right, D_right, R, T (metres, 3x1), rms_px,
// views, created, source, and when has_head: head_zero_offset_deg and head_pitch_offset_deg
// ([left, right]). Written atomically, and only a calibration readCalibration would accept.
void writeCalibration(const std::filesystem::path& path, const StereoCalibration& c);

// Refuses, one line naming the file and the field: a missing key, a matrix of the wrong size or
// type, non-finite numbers, fx or fy <= 0, a principal point outside the image, an image size
// <= 0, an R that is not a rotation (R R^T = I within 1e-6, det 1), T = 0, and a file that is not
// FileStorage YAML, XML or JSON at all.
StereoCalibration readCalibration(const std::filesystem::path& path);

// Opens an OpenCV FileStorage file for reading on a thread of its own and waits at most timeout:
// OpenCV 4.6's YAML parser loops forever on some malformed files (the fuzzer found one,
// tests/fuzz/known/). A parse that has not finished by then is left running (it ends with the
// process) and SmartError names the file. OpenCV's own exceptions come through as they are.
inline constexpr std::chrono::milliseconds kFileStorageParseTimeout{2000};
// A calibration file is about 2 kB; anything above this is refused before it is parsed.
inline constexpr std::size_t kMaxCalibrationFileBytes = std::size_t{1} << 20;
std::shared_ptr<cv::FileStorage> openFileStorageWithin(const std::string& file,
                                                       std::chrono::milliseconds timeout);

// Throws SmartError naming the file, the calibration's image size and the images' when they
// differ: a calibration holds for the image size it was made at only.
void requireImageSize(const StereoCalibration& c, int width, int height,
                      const std::filesystem::path& file);

}  // namespace smart
