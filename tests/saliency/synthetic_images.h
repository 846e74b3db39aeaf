// Synthetic test images for the saliency tests, drawn in the test (no files): a grey field with
// discs, and a field of equal-contrast shapes of which one is mirror-symmetric.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace smart::test {

inline const cv::Scalar kGrey(128, 128, 128);

// A w x h grey image with one filled disc of colour bgr at (cx, cy).
inline cv::Mat discOnGrey(int w, int h, cv::Point2d centre, double radius, cv::Scalar bgr) {
  cv::Mat image(h, w, CV_8UC3, kGrey);
  cv::circle(image, cv::Point(cvRound(centre.x * 16), cvRound(centre.y * 16)), cvRound(radius * 16),
             bgr, cv::FILLED, cv::LINE_AA, 4);
  return image;
}

struct ShapeField {
  cv::Mat image;
  cv::Point2d symmetric_centre;              // the one mirror-symmetric shape
  std::vector<cv::Point2d> clutter_centres;  // asymmetric shapes of the same grey and area
};

// A 3 x 2 grid of dark shapes on grey (320 x 240): a plus sign at grid cell symmetric_cell and
// asymmetric polygons (irregular, no mirror axis) elsewhere, all of the same grey level.
inline ShapeField symmetricAmongClutter(int symmetric_cell) {
  ShapeField field;
  field.image = cv::Mat(240, 320, CV_8UC3, kGrey);
  const cv::Scalar dark(40, 40, 40);
  // Irregular polygons (vertex offsets in pixels around the cell centre), each asymmetric.
  const std::vector<std::vector<cv::Point>> clutter = {
      {{-22, -18}, {20, -24}, {6, -2}, {24, 20}, {-10, 14}},
      {{-24, 10}, {-6, -24}, {22, -8}, {2, 4}, {12, 22}},
      {{-20, -22}, {4, -12}, {24, -20}, {16, 18}, {-24, 20}, {-8, 0}},
      {{-18, 24}, {-24, -10}, {2, -24}, {8, 6}, {24, 2}, {6, 22}},
      {{-24, -4}, {-4, -22}, {12, -14}, {24, 14}, {-6, 8}, {-14, 24}}};
  int next_clutter = 0;
  for (int cell = 0; cell < 6; ++cell) {
    const cv::Point centre(60 + (cell % 3) * 100, 65 + (cell / 3) * 110);
    if (cell == symmetric_cell) {
      cv::rectangle(field.image, centre + cv::Point(-24, -8), centre + cv::Point(24, 8), dark,
                    cv::FILLED);
      cv::rectangle(field.image, centre + cv::Point(-8, -24), centre + cv::Point(8, 24), dark,
                    cv::FILLED);
      field.symmetric_centre = centre;
      continue;
    }
    std::vector<cv::Point> polygon;
    for (const cv::Point& p : clutter[next_clutter++]) polygon.push_back(centre + p);
    cv::fillPoly(field.image, std::vector<std::vector<cv::Point>>{polygon}, dark, cv::LINE_AA);
    field.clutter_centres.emplace_back(centre);
  }
  return field;
}

}  // namespace smart::test
