// PNG output that never leaves a half-written file: encode in memory, write beside the target,
// rename. Also the project's data paths (models/, scenes/) as the build saw them.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace smart {

// 8-bit (1 or 3 channels, BGR) or 16-bit single-channel images.
void writePngAtomically(const std::filesystem::path& path, const cv::Mat& image);
// The PNG file's bytes (for writeFilesAtomically); throws SmartError for an empty image.
std::string encodePng(const cv::Mat& image);

inline constexpr long kMaxImageFilePixels = 8192L * 8192L;

// Reads an image as 8-bit BGR (flags cv::IMREAD_COLOR) or grey (cv::IMREAD_GRAYSCALE). Throws
// SmartError naming the file when it is missing, not a regular file, not an image, truncated (a
// JPEG without its end marker, a PNG libpng cannot finish), smaller than min_side pixels on a
// side or larger than max_pixels: the size comes from the header, before anything is decoded
// (PNG, JPEG, BMP, PNM, TIFF and WebP; other formats are refused). The decoder's own messages
// (libpng, libjpeg) do not reach stderr: a failure quotes the first one in its one line.
cv::Mat readImageFile(const std::filesystem::path& path, int flags, int min_side = 1,
                      long max_pixels = kMaxImageFilePixels);
cv::Mat readColorImage(const std::filesystem::path& path, int min_side = 1,
                       long max_pixels = kMaxImageFilePixels);

// Width and height from the header of a PNG (IHDR), JPEG (frame header SOFn), BMP, PNM (P1-P7),
// TIFF or BigTIFF (first directory) or WebP (VP8, VP8L, VP8X), without decoding; empty for other
// formats or a header too short to say. jpeg_scan_start, when given, receives the offset of the
// JPEG's first scan (0 for the others).
std::optional<cv::Size> imageSizeFromHeader(std::string_view bytes,
                                            size_t* jpeg_scan_start = nullptr);

// The folder holding models/ and scenes/: $SMART_HOME if set, else the source tree it was built
// from.
std::filesystem::path projectDataDir();
std::filesystem::path headModelFile();

}  // namespace smart
