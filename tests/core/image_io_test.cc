// Image headers: the size of every format the project reads comes from its header, before any
// decoding, so that a file claiming a huge image is refused without the allocation.
#include "core/image_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "support/scene_files.h"

namespace smart {
namespace {

using ::testing::HasSubstr;

std::string encoded(const std::string& ext, const cv::Mat& image,
                    const std::vector<int>& params = {}) {
  std::vector<unsigned char> bytes;
  EXPECT_TRUE(cv::imencode(ext, image, bytes, params)) << ext;
  return std::string(bytes.begin(), bytes.end());
}

std::string errorReading(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
  try {
    readColorImage(file);
  } catch (const SmartError& e) {
    return e.what();
  }
  return "";
}

TEST(ImageHeader, GivesTheSizeOfEveryFormatReadWithoutDecoding) {
  cv::Mat colour(23, 37, CV_8UC3), grey(23, 37, CV_8UC1);
  cv::randu(colour, 0, 255);
  cv::randu(grey, 0, 255);
  const std::vector<std::pair<std::string, std::string>> files = {
      {".png", encoded(".png", colour)},
      {".jpg", encoded(".jpg", colour)},
      {".bmp", encoded(".bmp", colour)},
      {".ppm", encoded(".ppm", colour)},
      {".pgm", encoded(".pgm", grey)},
      {".pgm ascii", encoded(".pgm", grey, {cv::IMWRITE_PXM_BINARY, 0})},
      {".pbm", encoded(".pbm", grey)},
      {".pam", encoded(".pam", colour)},
      {".tiff", encoded(".tiff", colour)},
      {".webp lossy", encoded(".webp", colour, {cv::IMWRITE_WEBP_QUALITY, 80})},
      {".webp lossless", encoded(".webp", colour, {cv::IMWRITE_WEBP_QUALITY, 101})},
  };
  for (const auto& [what, bytes] : files) {
    const std::optional<cv::Size> size = imageSizeFromHeader(bytes);
    ASSERT_TRUE(size.has_value()) << what;
    EXPECT_EQ(*size, cv::Size(37, 23)) << what;
  }
  // A header cut short says nothing.
  EXPECT_FALSE(imageSizeFromHeader(files[2].second.substr(0, 20)).has_value());
  EXPECT_FALSE(imageSizeFromHeader("P6\n37").has_value());
}

TEST(ImageHeader, HugeClaimsAndUnknownFormatsAreRefusedBeforeDecoding) {
  const std::filesystem::path dir = test::makeTempDir("image-header");
  cv::Mat colour(23, 37, CV_8UC3, cv::Scalar(90, 120, 200));
  // A BMP claiming 20000 x 20000 (1.2 GB once decoded).
  std::string bmp = encoded(".bmp", colour);
  for (int at : {18, 22}) bmp[at] = 0x20, bmp[at + 1] = 0x4e, bmp[at + 2] = 0, bmp[at + 3] = 0;
  EXPECT_THAT(errorReading(dir / "big.bmp", bmp),
              HasSubstr("big.bmp: image is 20000x20000 (header), larger than the limit"));
  EXPECT_THAT(
      errorReading(dir / "big.ppm", "P6\n# comment\n20000 20000\n255\n" + std::string(99, 'x')),
      HasSubstr("big.ppm: image is 20000x20000 (header)"));
  // Formats without a header the project reads (GIF is not even decoded by OpenCV; Sun raster
  // and Radiance HDR are) are refused by name, not decoded.
  EXPECT_THAT(errorReading(dir / "x.gif", "GIF89a" + std::string(64, '\0')),
              HasSubstr("x.gif: cannot decode: not a PNG, JPEG, BMP, PNM, TIFF or WebP image"));
  EXPECT_THAT(errorReading(dir / "x.ras", encoded(".ras", colour)),
              HasSubstr("x.ras: cannot decode: not a PNG, JPEG, BMP, PNM, TIFF or WebP image"));
  // Every readable format still reads.
  for (const std::string ext : {".png", ".bmp", ".ppm", ".tiff", ".webp"}) {
    std::ofstream(dir / ("ok" + ext), std::ios::binary) << encoded(ext, colour);
    EXPECT_EQ(readColorImage(dir / ("ok" + ext)).size(), colour.size()) << ext;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart
