#include "calibration/calibration_file.h"

#include <fmt/format.h>

#include <cmath>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <opencv2/core/persistence.hpp>
#include <thread>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_read.h"

namespace smart {
namespace {

constexpr const char* kCalibrationKeys[] = {"image_width", "image_height", "K_left",  "D_left",
                                            "K_right",     "D_right",      "R",       "T",
                                            "rms_px",      "views",        "created", "source"};

std::string sizeText(int rows, int cols) {
  return std::to_string(rows) + "x" + std::to_string(cols);
}

std::string depthText(int depth) {
  switch (depth) {
    case CV_8U:
      return "u";
    case CV_8S:
      return "c";
    case CV_16U:
      return "w";
    case CV_16S:
      return "s";
    case CV_32S:
      return "i";
    case CV_32F:
      return "f";
    case CV_64F:
      return "d";
    default:
      return "?";
  }
}

// The checks shared by reading and writing: everything but the file's syntax.
void validateCalibrationFields(const StereoCalibration& c, const std::string& file) {
  const auto fail = [&](const std::string& field, const std::string& what) {
    throw SmartError(file + ": " + field + ": " + what);
  };
  if (c.image_width <= 0)
    fail("image_width", "expected > 0, found " + std::to_string(c.image_width));
  if (c.image_height <= 0)
    fail("image_height", "expected > 0, found " + std::to_string(c.image_height));
  const std::pair<const char*, const cv::Matx33d*> Ks[] = {{"K_left", &c.K_left},
                                                           {"K_right", &c.K_right}};
  for (const auto& [name, K] : Ks) {
    if (!cv::checkRange(cv::Mat(*K))) fail(name, "non-finite number");
    const double fx = (*K)(0, 0), fy = (*K)(1, 1), cx = (*K)(0, 2), cy = (*K)(1, 2);
    if (fx <= 0 || fy <= 0)
      fail(name, "focal lengths must be > 0, found fx " + cv::format("%g", fx) + " fy " +
                     cv::format("%g", fy));
    if (cx < 0 || cx >= c.image_width || cy < 0 || cy >= c.image_height)
      fail(name, "principal point (" + cv::format("%g", cx) + ", " + cv::format("%g", cy) +
                     ") is outside the " + std::to_string(c.image_width) + "x" +
                     std::to_string(c.image_height) + " image");
    if ((*K)(1, 0) != 0 || (*K)(2, 0) != 0 || (*K)(2, 1) != 0 || (*K)(2, 2) != 1)
      fail(name, "expected a camera matrix [fx s cx; 0 fy cy; 0 0 1]");
  }
  const std::pair<const char*, const cv::Mat*> Ds[] = {{"D_left", &c.D_left},
                                                       {"D_right", &c.D_right}};
  for (const auto& [name, D] : Ds) {
    if (D->rows != 1 || D->cols != 5 || D->type() != CV_64F)
      fail(name, "expected a 1x5 matrix of doubles (k1 k2 p1 p2 k3), found " +
                     sizeText(D->rows, D->cols) + " " + depthText(D->depth()));
    if (!cv::checkRange(*D)) fail(name, "non-finite number");
  }
  if (!cv::checkRange(cv::Mat(c.R))) fail("R", "non-finite number");
  const double orthogonality = cv::norm(c.R * c.R.t() - cv::Matx33d::eye(), cv::NORM_INF);
  const double det = cv::determinant(c.R);
  if (orthogonality > 1e-6 || std::abs(det - 1) > 1e-6)
    fail("R", "not a rotation (|R R^T - I| = " + cv::format("%.3g", orthogonality) + ", det " +
                  cv::format("%.9g", det) + ")");
  if (!cv::checkRange(cv::Mat(c.T))) fail("T", "non-finite number");
  if (cv::norm(c.T) == 0) fail("T", "the baseline |T| is 0");
  if (!std::isfinite(c.rms_px) || c.rms_px < 0)
    fail("rms_px", "expected a finite number >= 0, found " + cv::format("%g", c.rms_px));
  if (c.views < 0) fail("views", "expected >= 0, found " + std::to_string(c.views));
  for (int ch = 0; ch < 3; ++ch) {
    if (!std::isfinite(c.right_gain[ch]) || c.right_gain[ch] < 0.2 || c.right_gain[ch] > 5)
      fail("right_gain_bgr",
           "expected gains in [0.2, 5], found " + cv::format("%g", c.right_gain[ch]));
    if (!std::isfinite(c.right_offset[ch]) || std::abs(c.right_offset[ch]) > 128)
      fail("right_offset_bgr", "expected offsets in [-128, 128] grey levels, found " +
                                   cv::format("%g", c.right_offset[ch]));
  }
  if (c.has_head)
    for (int e = 0; e < 2; ++e)
      if (!std::isfinite(c.zero_offset_deg[e]) || !std::isfinite(c.pitch_offset_deg[e]))
        fail("head_zero_offset_deg/head_pitch_offset_deg", "non-finite number");
}

// A matrix field: exactly rows x cols doubles (a vector field may be given either way round).
cv::Mat readMatrixField(const cv::FileStorage& fs, const std::string& key, int rows, int cols,
                        const std::string& file, bool vector) {
  const cv::FileNode node = fs[key];
  const std::string expected =
      "expected a " + sizeText(rows, cols) + " opencv-matrix of doubles (dt: d)";
  if (!node.isMap()) throw SmartError(file + ": " + key + ": " + expected);
  // The size the file declares is checked before OpenCV allocates it (rows: 100000000 asked for
  // 48 GB; found by the fuzzer).
  const cv::FileNode r = node["rows"], c = node["cols"];
  if (!r.isInt() || !c.isInt())
    throw SmartError(file + ": " + key + ": " + expected + ", found no rows and cols");
  const int declared_rows = static_cast<int>(r), declared_cols = static_cast<int>(c);
  if (!((declared_rows == rows && declared_cols == cols) ||
        (vector && declared_rows == cols && declared_cols == rows)))
    throw SmartError(file + ": " + key + ": " + expected + ", found " +
                     sizeText(declared_rows, declared_cols));
  cv::Mat m;
  try {
    node >> m;
  } catch (const std::exception&) {
    throw SmartError(file + ": " + key + ": " + expected + ", found an unreadable matrix");
  }
  if (vector && m.rows == cols && m.cols == rows) m = m.reshape(1, rows);
  if (m.rows != rows || m.cols != cols || m.type() != CV_64F)
    throw SmartError(file + ": " + key + ": " + expected + ", found " +
                     (m.empty() ? std::string("no matrix")
                                : sizeText(m.rows, m.cols) + " " + depthText(m.depth()) +
                                      (m.channels() > 1 ? " with channels" : "")));
  return m.clone();
}

double readNumberField(const cv::FileStorage& fs, const std::string& key, const std::string& file) {
  const cv::FileNode node = fs[key];
  if (!node.isReal() && !node.isInt()) throw SmartError(file + ": " + key + ": expected a number");
  return node.real();
}

int readIntField(const cv::FileStorage& fs, const std::string& key, const std::string& file) {
  const cv::FileNode node = fs[key];
  if (!node.isInt()) throw SmartError(file + ": " + key + ": expected an integer");
  return static_cast<int>(node);
}

std::string readTextField(const cv::FileStorage& fs, const std::string& key,
                          const std::string& file) {
  const cv::FileNode node = fs[key];
  if (!node.isString()) throw SmartError(file + ": " + key + ": expected a string");
  return node.string();
}

void readPairField(const cv::FileStorage& fs, const std::string& key, const std::string& file,
                   double out[2]) {
  const cv::FileNode node = fs[key];
  const std::string expected = file + ": " + key + ": expected [left, right] degrees";
  if (!node.isSeq() || node.size() != 2) throw SmartError(expected);
  for (int e = 0; e < 2; ++e) {
    if (!node[e].isReal() && !node[e].isInt()) throw SmartError(expected);
    out[e] = node[e].real();
    if (!std::isfinite(out[e])) throw SmartError(file + ": " + key + ": non-finite number");
  }
}

// An optional [b, g, r] field; absent keeps out as it is.
void readTripleField(const cv::FileStorage& fs, const std::string& key, const std::string& file,
                     cv::Vec3d& out) {
  const cv::FileNode node = fs[key];
  if (node.empty()) return;
  const std::string expected = file + ": " + key + ": expected [b, g, r] numbers";
  if (!node.isSeq() || node.size() != 3) throw SmartError(expected);
  for (int ch = 0; ch < 3; ++ch) {
    if (!node[ch].isReal() && !node[ch].isInt()) throw SmartError(expected);
    out[ch] = node[ch].real();
  }
}

// OpenCV's message without its location and line breaks: one line for the user.
std::string oneLine(std::string text) {
  for (char& ch : text)
    if (ch == '\n' || ch == '\r') ch = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

void writeCalibration(const std::filesystem::path& path, const StereoCalibration& c) {
  validateCalibrationFields(c, path.string());
  cv::FileStorage fs(
      ".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs.writeComment(
      " SMART stereo calibration (smart calibrate). K, D: OpenCV's pixel convention (pixel\n"
      " centres at integer coordinates), D = k1 k2 p1 p2 k3. R, T: cv::stereoCalibrate's, a point\n"
      " x_left in the left camera's frame is x_right = R x_left + T in the right's; T in metres.");
  fs << "image_width" << c.image_width << "image_height" << c.image_height;
  fs << "K_left" << cv::Mat(c.K_left) << "D_left" << c.D_left;
  fs << "K_right" << cv::Mat(c.K_right) << "D_right" << c.D_right;
  fs << "R" << cv::Mat(c.R) << "T" << cv::Mat(c.T);
  fs << "rms_px" << c.rms_px << "views" << c.views;
  fs << "created" << c.created << "source" << c.source;
  fs.writeComment(
      " Photometric: the right camera's BGR mapped to the left's, left = gain right + offset.");
  fs << "right_gain_bgr"
     << "[" << c.right_gain[0] << c.right_gain[1] << c.right_gain[2] << "]";
  fs << "right_offset_bgr"
     << "[" << c.right_offset[0] << c.right_offset[1] << c.right_offset[2] << "]";
  if (c.has_head) {
    fs.writeComment(
        " Head: true pan = encoder + zero offset; pitch offset: vertical misalignment.");
    fs << "head_zero_offset_deg"
       << "[" << c.zero_offset_deg[0] << c.zero_offset_deg[1] << "]";
    fs << "head_pitch_offset_deg"
       << "[" << c.pitch_offset_deg[0] << c.pitch_offset_deg[1] << "]";
  }
  writeTextAtomically(path, fs.releaseAndGetString());
}

std::shared_ptr<cv::FileStorage> openFileStorageWithin(const std::string& file,
                                                       std::chrono::milliseconds timeout) {
  struct Job {
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    std::shared_ptr<cv::FileStorage> storage = std::make_shared<cv::FileStorage>();
    std::exception_ptr error;
  };
  auto job = std::make_shared<Job>();
  std::thread([job, file] {
    std::exception_ptr error;
    try {
      job->storage->open(file, cv::FileStorage::READ);
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(job->mutex);
    job->error = error;
    job->done = true;
    job->finished.notify_all();
  }).detach();
  std::unique_lock<std::mutex> lock(job->mutex);
  if (!job->finished.wait_for(lock, timeout, [&] { return job->done; }))
    throw SmartError(fmt::format(
        "{}: not an OpenCV FileStorage YAML/XML file (OpenCV's parser did not finish within "
        "{:.1f} s; it loops on some malformed files)",
        file, timeout.count() / 1000.0));
  if (job->error) std::rethrow_exception(job->error);
  return job->storage;
}

StereoCalibration readCalibration(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  require(std::filesystem::is_regular_file(path, ec),
          "cannot read calibration " + file + ": no such file");
  // Several YAML documents are refused before OpenCV parses them: its parser takes seconds on a
  // few kilobytes of them (the fuzzer found 1.5 kB taking 2 s), and a calibration is one
  // document. A document starts with a line "---"; OpenCV writes one, after "%YAML:1.0".
  const std::string text = readFileBytes(path, "calibration file", kMaxCalibrationFileBytes);
  int documents = 0;
  for (size_t at = 0; at < text.size(); at = text.find('\n', at) + 1) {
    if (text.compare(at, 3, "---") == 0) ++documents;
    if (text.find('\n', at) == std::string::npos) break;
  }
  require(documents <= 1,
          file + ": more than one YAML document (\"---\"); a calibration file is one");
  std::shared_ptr<cv::FileStorage> storage;
  try {
    storage = openFileStorageWithin(file, kFileStorageParseTimeout);
  } catch (const SmartError&) {
    throw;
  } catch (const cv::Exception& e) {
    // OpenCV's parse errors are sentences ("Input file is invalid"), its failed asserts one word.
    const std::string why = oneLine(e.err);
    throw SmartError(file + ": not an OpenCV FileStorage YAML/XML file" +
                     (why.find(' ') != std::string::npos ? " (" + why + ")" : ""));
  } catch (const std::exception& e) {
    // OpenCV's parser itself failing on a malformed file (a length_error from a string size it
    // read, found by the fuzzer).
    throw SmartError(file + ": not an OpenCV FileStorage YAML/XML file (" + e.what() + ")");
  }
  const cv::FileStorage& fs = *storage;
  require(fs.isOpened() && fs.root().isMap() && fs.root().size() > 0,
          file + ": not an OpenCV FileStorage YAML/XML file");
  // FileStorage's [] looks a key up in every YAML document of the file in turn and asserts on one
  // that is not a map (found by the fuzzer: a file of several "---" documents). A calibration is
  // one document.
  require(fs.root(1).empty(),
          file + ": more than one YAML document (\"---\"); a calibration file is one");
  for (const char* key : kCalibrationKeys)
    require(!fs[key].empty(), file + ": " + key + ": missing key");

  StereoCalibration c;
  c.image_width = readIntField(fs, "image_width", file);
  c.image_height = readIntField(fs, "image_height", file);
  c.K_left = cv::Matx33d(readMatrixField(fs, "K_left", 3, 3, file, false));
  c.K_right = cv::Matx33d(readMatrixField(fs, "K_right", 3, 3, file, false));
  c.D_left = readMatrixField(fs, "D_left", 1, 5, file, true);
  c.D_right = readMatrixField(fs, "D_right", 1, 5, file, true);
  c.R = cv::Matx33d(readMatrixField(fs, "R", 3, 3, file, false));
  c.T = cv::Vec3d(readMatrixField(fs, "T", 3, 1, file, true));
  c.rms_px = readNumberField(fs, "rms_px", file);
  c.views = readIntField(fs, "views", file);
  c.created = readTextField(fs, "created", file);
  c.source = readTextField(fs, "source", file);
  // Optional (files from before the photometric calibration): identity.
  readTripleField(fs, "right_gain_bgr", file, c.right_gain);
  readTripleField(fs, "right_offset_bgr", file, c.right_offset);
  const bool zero = !fs["head_zero_offset_deg"].empty();
  const bool pitch = !fs["head_pitch_offset_deg"].empty();
  require(zero == pitch, file + ": " + (zero ? "head_pitch_offset_deg" : "head_zero_offset_deg") +
                             ": missing key (the head's two offsets come together)");
  if (zero) {
    c.has_head = true;
    readPairField(fs, "head_zero_offset_deg", file, c.zero_offset_deg);
    readPairField(fs, "head_pitch_offset_deg", file, c.pitch_offset_deg);
  }
  validateCalibrationFields(c, file);
  return c;
}

void requireImageSize(const StereoCalibration& c, int width, int height,
                      const std::filesystem::path& file) {
  require(c.image_width == width && c.image_height == height,
          file.string() + ": the calibration is for " + std::to_string(c.image_width) + "x" +
              std::to_string(c.image_height) + " images, these are " + std::to_string(width) + "x" +
              std::to_string(height) + " (calibrate at the size the cameras deliver)");
}

}  // namespace smart
