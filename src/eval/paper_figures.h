// Figures of the paper's section 4.2 for people: captioned panels (images, scan paths, maps)
// tiled into one PNG. Deterministic: the same inputs give the same bytes.
// Input: CV_8UC3 / CV_8UC1 / CV_32FC1 panels; output: one CV_8UC3 image or a PNG file.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace smart {

struct FigurePanel {
  cv::Mat image;        // CV_8UC3 BGR or CV_8UC1; shown at panel_size
  std::string caption;  // one line above the image
};

// A CV_32FC1 map as a false-colour panel image of size (OpenCV's JET colour map, value * 255 /
// max(1, map maximum), as mapToImage8).
cv::Mat mapPanelImage(const cv::Mat& map, cv::Size size);

// Panels in rows (each row left to right), each scaled to panel_size with its caption above and
// the title on top; white background, 4 px gaps.
cv::Mat composeFigure(const std::string& title, const std::vector<std::vector<FigurePanel>>& rows,
                      cv::Size panel_size);

// composeFigure written with writePngAtomically.
void writeFigure(const std::filesystem::path& png, const std::string& title,
                 const std::vector<std::vector<FigurePanel>>& rows, cv::Size panel_size);

}  // namespace smart
