// Test support: small MJCF scenes written to a temp folder that include the real head model.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "sim/mujoco_head.h"

namespace smart::test {

// Writes <mujoco><include head/> BODY </mujoco> (BODY goes inside <worldbody>; ASSETS inside
// <asset>, CUSTOM inside <custom>) into dir/name and returns its path.
std::filesystem::path writeSceneWithHead(const std::filesystem::path& dir, const std::string& name,
                                         const std::string& body, const std::string& assets = "",
                                         const std::string& custom = "");

// An object's silhouette in a rendered segmentation image (CV_16UC1 ids): its centroid and, on the
// centroid's row, its leftmost and rightmost pixels (pixel centres at integers).
struct Silhouette {
  cv::Point2d centroid;
  cv::Point2d left_edge, right_edge;
  int pixels = 0;
};
Silhouette silhouetteOf(const cv::Mat& segmentation, int id);

// The segmentation id of the scene object called name, -1 when there is none.
int objectIdOf(const MujocoHead& head, const std::string& name);

}  // namespace smart::test
