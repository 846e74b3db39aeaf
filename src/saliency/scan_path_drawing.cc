#include "saliency/scan_path_drawing.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <string>

namespace smart {

cv::Mat drawScanPath(const cv::Mat& image, const std::vector<AttendedRegion>& regions) {
  cv::Mat canvas;
  if (image.channels() == 1)
    cv::cvtColor(image, canvas, cv::COLOR_GRAY2BGR);
  else
    canvas = image.clone();
  const int thickness = std::max(1, std::min(canvas.cols, canvas.rows) / 200);
  const double font = std::max(0.4, std::min(canvas.cols, canvas.rows) / 400.0);
  const int shift = 4;  // sub-pixel drawing: coordinates in 1/16 pixel
  auto fixed = [](double x, double y) { return cv::Point(cvRound(x * 16), cvRound(y * 16)); };
  for (size_t i = 1; i < regions.size(); ++i)
    cv::line(canvas, fixed(regions[i - 1].x, regions[i - 1].y), fixed(regions[i].x, regions[i].y),
             cv::Scalar(255, 255, 0), thickness, cv::LINE_AA, shift);
  for (const AttendedRegion& r : regions) {
    cv::circle(canvas, fixed(r.x, r.y), cvRound(r.radius * 16), cv::Scalar(0, 255, 255), thickness,
               cv::LINE_AA, shift);
    const std::string label = std::to_string(r.rank);
    int baseline = 0;
    const cv::Size text =
        cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, font, thickness + 1, &baseline);
    const cv::Point at(cvRound(r.x) - text.width / 2, cvRound(r.y) + text.height / 2);
    cv::putText(canvas, label, at, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0),
                thickness + 3, cv::LINE_AA);
    cv::putText(canvas, label, at, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 255, 255),
                thickness + 1, cv::LINE_AA);
  }
  return canvas;
}

cv::Mat mapToImage8(const cv::Mat& map, cv::Size size) {
  double max_value = 0;
  cv::minMaxLoc(map, nullptr, &max_value);
  cv::Mat resized, out;
  cv::resize(map, resized, size, 0, 0, cv::INTER_LINEAR);
  resized.convertTo(out, CV_8U, 255.0 / std::max(1.0, max_value));
  return out;
}

}  // namespace smart
