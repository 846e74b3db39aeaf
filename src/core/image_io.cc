#include "core/image_io.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_read.h"

namespace smart {

std::string encodePng(const cv::Mat& image) {
  require(!image.empty(), "cannot encode an empty image as PNG");
  std::vector<unsigned char> bytes;
  require(cv::imencode(".png", image, bytes), "cannot encode the image as PNG");
  return std::string(bytes.begin(), bytes.end());
}

void writePngAtomically(const std::filesystem::path& path, const cv::Mat& image) {
  require(!image.empty(), "cannot write " + path.string() + ": empty image");
  std::string bytes;
  try {
    bytes = encodePng(image);
  } catch (const SmartError&) {
    throw SmartError("cannot encode " + path.string() + " as PNG");
  }
  writeTextAtomically(path, bytes);
}

namespace {

uint32_t bigEndian(std::string_view b, size_t at, int bytes) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

// The decoder's messages go to a temporary file while it runs (libpng and libjpeg print to
// stderr); read back, they are quoted in a failure. The CLI reads its images before any other
// thread writes to stderr.
class StderrCapture {
 public:
  StderrCapture() {
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_ = file_ ? ::dup(STDERR_FILENO) : -1;
    if (saved_ >= 0) ::dup2(::fileno(file_), STDERR_FILENO);
  }
  ~StderrCapture() { text(); }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;
  // Restores stderr and returns the first line written meanwhile.
  std::string text() {
    std::string line;
    if (saved_ >= 0) {
      std::fflush(stderr);
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
      saved_ = -1;
      std::rewind(file_);
      char buffer[256];
      if (std::fgets(buffer, sizeof buffer, file_)) line = buffer;
      while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    }
    if (file_) std::fclose(file_);
    file_ = nullptr;
    return line;
  }

 private:
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

}  // namespace

std::optional<cv::Size> imageSizeFromHeader(std::string_view b, size_t* jpeg_scan_start) {
  static constexpr std::string_view kPng("\x89PNG\r\n\x1a\n", 8);
  if (b.size() >= 24 && b.substr(0, 8) == kPng && b.substr(12, 4) == "IHDR") {
    if (jpeg_scan_start) *jpeg_scan_start = 0;
    return cv::Size(static_cast<int>(std::min<uint32_t>(bigEndian(b, 16, 4), INT32_MAX)),
                    static_cast<int>(std::min<uint32_t>(bigEndian(b, 20, 4), INT32_MAX)));
  }
  if (b.size() < 4 || static_cast<unsigned char>(b[0]) != 0xFF ||
      static_cast<unsigned char>(b[1]) != 0xD8)
    return std::nullopt;
  // JPEG: segments after SOI; APPn and the rest are skipped by their length, so a thumbnail in
  // the EXIF segment is not taken for the image.
  std::optional<cv::Size> size;
  size_t at = 2;
  while (at + 4 <= b.size()) {
    if (static_cast<unsigned char>(b[at]) != 0xFF) return std::nullopt;
    const unsigned marker = static_cast<unsigned char>(b[at + 1]);
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    const uint32_t length = bigEndian(b, at + 2, 2);
    if (length < 2) return std::nullopt;
    const bool frame =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame && at + 9 <= b.size())
      size = cv::Size(static_cast<int>(bigEndian(b, at + 7, 2)),
                      static_cast<int>(bigEndian(b, at + 5, 2)));
    if (marker == 0xDA) {  // start of scan: the header is over
      if (jpeg_scan_start) *jpeg_scan_start = at;
      return size;
    }
    at += 2 + length;
  }
  return std::nullopt;
}

cv::Mat readImageFile(const std::filesystem::path& path, int flags, int min_side, long max_pixels) {
  const std::string name = path.string();
  const std::string bytes = readFileBytes(path, "image file", std::size_t{1} << 30);
  size_t scan = 0;
  const std::optional<cv::Size> header = imageSizeFromHeader(bytes, &scan);
  if (header)
    require(static_cast<long>(header->width) * header->height <= max_pixels,
            fmt::format("{}: image is {}x{} (header), larger than the limit of {} pixels", name,
                        header->width, header->height, max_pixels));
  // A JPEG cut short decodes with a warning into a partly grey image: its end marker must follow
  // the scans (inside the entropy-coded data 0xFF is always followed by 0x00 or a restart).
  if (header && scan > 0)
    require(bytes.find("\xFF\xD9", scan) != std::string::npos,
            name + ": truncated JPEG (no end-of-image marker after the scan data)");
  cv::Mat image;
  std::string decoder_message;
  {
    StderrCapture capture;
    try {
      image = cv::imdecode(
          cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())),
          flags);
    } catch (const cv::Exception& e) {
      image.release();
    }
    decoder_message = capture.text();
  }
  require(!image.empty(), name + ": cannot decode the image (not a PNG/JPEG/... file?)" +
                              (decoder_message.empty() ? "" : ": " + decoder_message));
  require(image.cols >= min_side && image.rows >= min_side,
          name + ": image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
              ", needs at least " + std::to_string(min_side) + " pixels on a side");
  require(static_cast<long>(image.cols) * image.rows <= max_pixels,
          fmt::format("{}: image is {}x{}, larger than the limit of {} pixels", name, image.cols,
                      image.rows, max_pixels));
  return image;
}

cv::Mat readColorImage(const std::filesystem::path& path, int min_side, long max_pixels) {
  return readImageFile(path, cv::IMREAD_COLOR, min_side, max_pixels);
}

std::filesystem::path projectDataDir() {
  if (const char* home = std::getenv("SMART_HOME"); home && *home) return home;
  return SMART_DEFAULT_DATA_DIR;
}

std::filesystem::path headModelFile() { return projectDataDir() / "models" / "smart_head.xml"; }

}  // namespace smart
