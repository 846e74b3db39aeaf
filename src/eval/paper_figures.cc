#include "eval/paper_figures.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/image_io.h"
#include "saliency/scan_path_drawing.h"

namespace smart {
namespace {

constexpr int kGap = 4, kCaptionHeight = 18, kTitleHeight = 24;
const cv::Scalar kWhite(255, 255, 255), kBlack(0, 0, 0);

cv::Mat asColor(const cv::Mat& image, cv::Size size) {
  cv::Mat bgr, scaled;
  if (image.channels() == 1)
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  else
    bgr = image;
  cv::resize(bgr, scaled, size, 0, 0, cv::INTER_AREA);
  return scaled;
}

// Text at (x, baseline y), its scale reduced until it fits in max_width pixels.
void putFittedText(cv::Mat& image, const std::string& text, cv::Point origin, double scale,
                   int max_width) {
  int baseline = 0;
  while (scale > 0.2 &&
         cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width > max_width)
    scale *= 0.9;
  cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, kBlack, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat mapPanelImage(const cv::Mat& map, cv::Size size) {
  cv::Mat coloured;
  cv::applyColorMap(mapToImage8(map, size), coloured, cv::COLORMAP_JET);
  return coloured;
}

cv::Mat composeFigure(const std::string& title, const std::vector<std::vector<FigurePanel>>& rows,
                      cv::Size panel_size) {
  require(!rows.empty() && panel_size.area() > 0, "figure \"" + title + "\": no panels");
  size_t columns = 0;
  for (const auto& row : rows) columns = std::max(columns, row.size());
  const int cell_h = kCaptionHeight + panel_size.height;
  const int width = kGap + static_cast<int>(columns) * (panel_size.width + kGap);
  const int height = kTitleHeight + static_cast<int>(rows.size()) * (cell_h + kGap) + kGap;
  cv::Mat figure(height, width, CV_8UC3, kWhite);
  putFittedText(figure, title, {kGap, 17}, 0.5, width - 2 * kGap);
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[r].size(); ++c) {
      const FigurePanel& panel = rows[r][c];
      require(!panel.image.empty(),
              "figure \"" + title + "\": panel \"" + panel.caption + "\" is empty");
      const int x = kGap + static_cast<int>(c) * (panel_size.width + kGap);
      const int y = kTitleHeight + static_cast<int>(r) * (cell_h + kGap);
      putFittedText(figure, panel.caption, {x, y + 13}, 0.4, panel_size.width);
      asColor(panel.image, panel_size)
          .copyTo(figure(cv::Rect(x, y + kCaptionHeight, panel_size.width, panel_size.height)));
    }
  return figure;
}

void writeFigure(const std::filesystem::path& png, const std::string& title,
                 const std::vector<std::vector<FigurePanel>>& rows, cv::Size panel_size) {
  writePngAtomically(png, composeFigure(title, rows, panel_size));
}

}  // namespace smart
