#include "core/image_io.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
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

uint64_t bigEndian(std::string_view b, size_t at, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

uint64_t littleEndian(std::string_view b, size_t at, int bytes) {
  uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

// A size as the decoders see it, clamped into int (a header may claim 4 billion pixels).
cv::Size sizeOf(uint64_t width, uint64_t height) {
  return cv::Size(static_cast<int>(std::min<uint64_t>(width, INT32_MAX)),
                  static_cast<int>(std::min<uint64_t>(height, INT32_MAX)));
}

// BMP: BITMAPCOREHEADER (16-bit sizes) or a later info header (32-bit, negative height is
// top-down).
std::optional<cv::Size> bmpSize(std::string_view b) {
  if (b.size() < 26 || b.substr(0, 2) != "BM") return std::nullopt;
  if (littleEndian(b, 14, 4) == 12) return sizeOf(littleEndian(b, 18, 2), littleEndian(b, 20, 2));
  const auto height = static_cast<int32_t>(littleEndian(b, 22, 4));
  return sizeOf(littleEndian(b, 18, 4), height < 0 ? -static_cast<int64_t>(height) : height);
}

// Netpbm: P1-P6 give width and height as the first two numbers after the magic (comments from
// '#' to the end of the line); P7 (PAM) has WIDTH and HEIGHT lines before ENDHDR.
std::optional<cv::Size> pnmSize(std::string_view b) {
  if (b.size() < 3 || b[0] != 'P' || b[1] < '1' || b[1] > '7' ||
      !std::isspace(static_cast<unsigned char>(b[2])))
    return std::nullopt;
  const std::string_view head = b.substr(0, std::min<size_t>(b.size(), 4096));
  auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  size_t at = 2;
  auto number = [&]() -> std::optional<uint64_t> {
    while (at < head.size() && (space(head[at]) || head[at] == '#')) {
      if (head[at] == '#')
        while (at < head.size() && head[at] != '\n') ++at;
      else
        ++at;
    }
    if (at >= head.size() || !digit(head[at])) return std::nullopt;
    uint64_t v = 0;
    while (at < head.size() && digit(head[at]) && v < (uint64_t{1} << 40))
      v = v * 10 + (head[at++] - '0');
    return v;
  };
  if (b[1] != '7') {
    const auto width = number(), height = number();
    if (!width || !height) return std::nullopt;
    return sizeOf(*width, *height);
  }
  std::optional<uint64_t> width, height;
  while (at < head.size()) {
    const size_t end = std::min(head.find('\n', at), head.size());
    const std::string_view line = head.substr(at, end - at);
    auto valueOf = [&](std::string_view key) -> std::optional<uint64_t> {
      if (line.substr(0, key.size()) != key) return std::nullopt;
      const std::string rest(line.substr(key.size()));
      char* stop = nullptr;
      const unsigned long long v = std::strtoull(rest.c_str(), &stop, 10);
      return stop != rest.c_str() ? std::optional<uint64_t>(v) : std::nullopt;
    };
    if (auto v = valueOf("WIDTH ")) width = v;
    if (auto v = valueOf("HEIGHT ")) height = v;
    if (line.substr(0, 6) == "ENDHDR") break;
    at = end + 1;
  }
  if (!width || !height) return std::nullopt;
  return sizeOf(*width, *height);
}

// TIFF and BigTIFF: ImageWidth (256) and ImageLength (257) of the first image file directory,
// the image OpenCV decodes.
std::optional<cv::Size> tiffSize(std::string_view b) {
  if (b.size() < 8) return std::nullopt;
  const bool little = b.substr(0, 2) == "II";
  if (!little && b.substr(0, 2) != "MM") return std::nullopt;
  auto read = [&](size_t at, int bytes) -> std::optional<uint64_t> {
    if (at + bytes > b.size()) return std::nullopt;
    return little ? littleEndian(b, at, bytes) : bigEndian(b, at, bytes);
  };
  const uint64_t magic = *read(2, 2);
  if (magic != 42 && magic != 43) return std::nullopt;
  const bool big = magic == 43;
  const auto ifd = big ? read(8, 8) : read(4, 4);
  if (!ifd) return std::nullopt;
  const auto count = big ? read(*ifd, 8) : read(*ifd, 2);
  if (!count) return std::nullopt;
  const size_t entry_size = big ? 20 : 12, first = *ifd + (big ? 8 : 2);
  std::optional<uint64_t> width, height;
  for (uint64_t i = 0; i < std::min<uint64_t>(*count, 4096); ++i) {
    const size_t at = first + i * entry_size;
    const auto tag = read(at, 2), type = read(at + 2, 2);
    if (!tag || !type) return std::nullopt;
    if (*tag != 256 && *tag != 257) continue;
    const size_t value_at = at + (big ? 12 : 8);
    const auto value = *type == 3    ? read(value_at, 2)
                       : *type == 4  ? read(value_at, 4)
                       : *type == 16 ? read(value_at, 8)
                                     : std::nullopt;
    if (!value) return std::nullopt;
    (*tag == 256 ? width : height) = value;
  }
  if (!width || !height) return std::nullopt;
  return sizeOf(*width, *height);
}

// WebP: the lossy (VP8), lossless (VP8L) or extended (VP8X, the canvas) bitstream header.
std::optional<cv::Size> webpSize(std::string_view b) {
  if (b.size() < 30 || b.substr(0, 4) != "RIFF" || b.substr(8, 4) != "WEBP") return std::nullopt;
  const std::string_view chunk = b.substr(12, 4);
  if (chunk == "VP8 " && b.substr(23, 3) == "\x9d\x01\x2a")
    return sizeOf(littleEndian(b, 26, 2) & 0x3fff, littleEndian(b, 28, 2) & 0x3fff);
  if (chunk == "VP8L" && static_cast<unsigned char>(b[20]) == 0x2f) {
    const uint64_t bits = littleEndian(b, 21, 4);
    return sizeOf((bits & 0x3fff) + 1, ((bits >> 14) & 0x3fff) + 1);
  }
  if (chunk == "VP8X") return sizeOf(littleEndian(b, 24, 3) + 1, littleEndian(b, 27, 3) + 1);
  return std::nullopt;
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
    return sizeOf(bigEndian(b, 16, 4), bigEndian(b, 20, 4));
  }
  if (b.size() < 4 || static_cast<unsigned char>(b[0]) != 0xFF ||
      static_cast<unsigned char>(b[1]) != 0xD8) {
    if (auto size = bmpSize(b)) return size;
    if (auto size = pnmSize(b)) return size;
    if (auto size = tiffSize(b)) return size;
    return webpSize(b);
  }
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
      size = sizeOf(bigEndian(b, at + 7, 2), bigEndian(b, at + 5, 2));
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
  // Only formats whose size the header gives are decoded: OpenCV would allocate whatever an
  // unknown format claims (up to 2^30 pixels) before anything is checked.
  require(header.has_value(), name +
                                  ": cannot decode: not a PNG, JPEG, BMP, PNM, TIFF or WebP image "
                                  "(or its header is cut short)");
  require(static_cast<long>(header->width) * header->height <= max_pixels,
          fmt::format("{}: image is {}x{} (header), larger than the limit of {} pixels", name,
                      header->width, header->height, max_pixels));
  // A JPEG cut short decodes with a warning into a partly grey image: its end marker must follow
  // the scans (inside the entropy-coded data 0xFF is always followed by 0x00 or a restart).
  if (scan > 0)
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
  require(!image.empty(), name + ": cannot decode the image" +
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
