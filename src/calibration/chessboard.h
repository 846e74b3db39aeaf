// Chessboard targets for calibration: the board's geometry (inner corners, square size) and its
// corners in an image. In: a BGR or grey image. Out: sub-pixel corners in OpenCV's order, or none.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace smart {

struct ChessboardSpec {
  cv::Size inner_corners{9, 6};  // corners per row (width) and per column (height)
  double square_m = 0.025;       // side of one square, metres

  // "9x6" and a square side in metres; bad text or a side <= 0 -> SmartError naming --board or
  // --square.
  static ChessboardSpec parse(const std::string& corners, double square_m);
  // The inner corners on the z = 0 plane, metres, row-major as findChessboardCorners orders them.
  std::vector<cv::Point3f> objectPoints() const;
  // "9x6"
  std::string text() const;
};

// Corners of the board in a BGR or grey image, refined with cornerSubPix (window chosen for the
// board's squares as the image shows them); nullopt when not found.
std::optional<std::vector<cv::Point2f>> findChessboard(const cv::Mat& image,
                                                       const ChessboardSpec& board);

// The mean BGR colour of the board's white and of its black squares (the squares between the
// found corners, sampled in their middle half): what a camera makes of one known reflectance.
struct BoardColours {
  cv::Vec3d white{0, 0, 0}, black{0, 0, 0};
};
BoardColours boardColours(const cv::Mat& bgr, const std::vector<cv::Point2f>& corners,
                          const ChessboardSpec& board);

}  // namespace smart
