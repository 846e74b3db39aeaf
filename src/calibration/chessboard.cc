#include "calibration/chessboard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace smart {
namespace {

// The shortest distance between two neighbouring corners of the grid, pixels.
double shortestCornerSpacing(const std::vector<cv::Point2f>& corners, cv::Size grid) {
  double shortest = std::numeric_limits<double>::infinity();
  for (int r = 0; r < grid.height; ++r)
    for (int c = 0; c < grid.width; ++c) {
      const cv::Point2f p = corners[r * grid.width + c];
      if (c + 1 < grid.width)
        shortest = std::min(shortest, cv::norm(corners[r * grid.width + c + 1] - p));
      if (r + 1 < grid.height)
        shortest = std::min(shortest, cv::norm(corners[(r + 1) * grid.width + c] - p));
    }
  return shortest;
}

}  // namespace

ChessboardSpec ChessboardSpec::parse(const std::string& corners, double square_m) {
  const std::string what = "--board '" + corners +
                           "': expected inner corners as COLSxROWS, both at least 3, e.g. 9x6 "
                           "for a board of 10x7 squares";
  const size_t x = corners.find_first_of("xX");
  require(x != std::string::npos && x > 0 && x + 1 < corners.size(), what);
  const std::string cols = corners.substr(0, x), rows = corners.substr(x + 1);
  const auto digits = [](const std::string& s) {
    return s.size() <= 4 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  require(digits(cols) && digits(rows), what);
  ChessboardSpec spec;
  spec.inner_corners = cv::Size(std::stoi(cols), std::stoi(rows));
  require(spec.inner_corners.width >= 3 && spec.inner_corners.height >= 3, what);
  require(std::isfinite(square_m) && square_m > 0,
          "--square " + cv::format("%g", square_m) +
              ": expected the side of one square in metres, > 0 (e.g. 0.025)");
  spec.square_m = square_m;
  return spec;
}

std::vector<cv::Point3f> ChessboardSpec::objectPoints() const {
  std::vector<cv::Point3f> points;
  points.reserve(inner_corners.area());
  for (int r = 0; r < inner_corners.height; ++r)
    for (int c = 0; c < inner_corners.width; ++c)
      points.emplace_back(static_cast<float>(c * square_m), static_cast<float>(r * square_m), 0.f);
  return points;
}

std::string ChessboardSpec::text() const {
  return std::to_string(inner_corners.width) + "x" + std::to_string(inner_corners.height);
}

std::optional<std::vector<cv::Point2f>> findChessboard(const cv::Mat& image,
                                                       const ChessboardSpec& board) {
  require(
      !image.empty() && image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3),
      "findChessboard: expected an 8-bit grey or BGR image");
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    grey = image;
  constexpr int kFlags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
  std::vector<cv::Point2f> corners;
  bool found = cv::findChessboardCorners(grey, board.inner_corners, corners, kFlags);
  // A board whose squares are only a few pixels wide is often found at twice the size (as
  // OpenCV's stereo_calib sample does); large images are not worth enlarging.
  if (!found && std::max(grey.cols, grey.rows) < 1000) {
    cv::Mat twice;
    cv::resize(grey, twice, cv::Size(), 2, 2, cv::INTER_LINEAR_EXACT);
    found = cv::findChessboardCorners(twice, board.inner_corners, corners, kFlags);
    for (cv::Point2f& p : corners) p *= 0.5f;
  }
  if (!found || static_cast<int>(corners.size()) != board.inner_corners.area()) return std::nullopt;
  // Half-window: 0.3 of the shortest corner spacing, so that the window holds only the two edges
  // through its corner, and at least 3 px, as the detector's corners can be 2-3 px off (and
  // cornerSubPix leaves a corner where it was when it would move out of the window). A window fixed
  // by the image size does not fit: OpenCV's sample's 11 px (a 23 px window) at 640x480 spans
  // whole squares of a board 0.5 m away and doubles the stereo RMS on its own images; beyond 0.4
  // of the spacing the error rose there too (docs/CALIBRATION.md).
  const double spacing = shortestCornerSpacing(corners, board.inner_corners);
  const int half = std::max(3, static_cast<int>(std::lround(0.3 * spacing)));
  cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01));
  return corners;
}

BoardColours boardColours(const cv::Mat& bgr, const std::vector<cv::Point2f>& corners,
                          const ChessboardSpec& board) {
  const int cols = board.inner_corners.width, rows = board.inner_corners.height;
  require(bgr.type() == CV_8UC3, "boardColours: a BGR image is needed");
  require(static_cast<int>(corners.size()) == cols * rows,
          "boardColours: " + std::to_string(corners.size()) + " corners for a " + board.text() +
              " board");
  // The squares between inner corners, by the parity of their index: one parity is white, the
  // other black, whichever end OpenCV started from.
  cv::Vec3d sum[2] = {{0, 0, 0}, {0, 0, 0}};
  int count[2] = {0, 0};
  for (int j = 0; j + 1 < rows; ++j)
    for (int i = 0; i + 1 < cols; ++i) {
      const cv::Point2f a = corners[j * cols + i], b = corners[j * cols + i + 1],
                        c = corners[(j + 1) * cols + i], d = corners[(j + 1) * cols + i + 1];
      const cv::Point2f centre = 0.25f * (a + b + c + d);
      // The middle half of the square: away from its edges' blur.
      const float half = 0.125f * static_cast<float>(cv::norm(d - a) + cv::norm(c - b));
      const cv::Rect box(cv::Point(cvRound(centre.x - half), cvRound(centre.y - half)),
                         cv::Point(cvRound(centre.x + half) + 1, cvRound(centre.y + half) + 1));
      const cv::Rect inside = box & cv::Rect(0, 0, bgr.cols, bgr.rows);
      if (inside.area() == 0) continue;
      const cv::Scalar m = cv::mean(bgr(inside));
      const int parity = (i + j) % 2;
      sum[parity] += cv::Vec3d(m[0], m[1], m[2]);
      ++count[parity];
    }
  BoardColours out;
  if (count[0] == 0 || count[1] == 0) return out;
  const cv::Vec3d m0 = sum[0] / count[0], m1 = sum[1] / count[1];
  const bool first_white = m0[0] + m0[1] + m0[2] > m1[0] + m1[1] + m1[2];
  out.white = first_white ? m0 : m1;
  out.black = first_white ? m1 : m0;
  return out;
}

}  // namespace smart
