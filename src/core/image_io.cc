#include "core/image_io.h"

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace smart {

void writePngAtomically(const std::filesystem::path& path, const cv::Mat& image) {
  require(!image.empty(), "cannot write " + path.string() + ": empty image");
  std::vector<unsigned char> bytes;
  require(cv::imencode(".png", image, bytes), "cannot encode " + path.string() + " as PNG");
  writeFileAtomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  });
}

cv::Mat readColorImage(const std::filesystem::path& path, int min_side) {
  std::error_code ec;
  require(std::filesystem::is_regular_file(path, ec), path.string() + ": image file not found");
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_COLOR);
  require(!image.empty(), path.string() + ": cannot decode the image (not a PNG/JPEG/... file?)");
  require(image.cols >= min_side && image.rows >= min_side,
          path.string() + ": image is " + std::to_string(image.cols) + "x" +
              std::to_string(image.rows) + ", needs at least " + std::to_string(min_side) +
              " pixels on a side");
  return image;
}

std::filesystem::path projectDataDir() {
  if (const char* home = std::getenv("SMART_HOME"); home && *home) return home;
  return SMART_DEFAULT_DATA_DIR;
}

std::filesystem::path headModelFile() { return projectDataDir() / "models" / "smart_head.xml"; }

}  // namespace smart
