#include "support/scene_files.h"

#include <cmath>
#include <fstream>

#include "core/image_io.h"
#include "sim/scene_generator.h"

namespace smart::test {

std::filesystem::path writeSceneWithHead(const std::filesystem::path& dir, const std::string& name,
                                         const std::string& body, const std::string& assets,
                                         const std::string& custom) {
  const std::filesystem::path path = dir / name;
  std::ofstream out(path);
  out << "<mujoco model=\"test\">\n  <include file=\"" << headIncludePathFor(path, headModelFile())
      << "\"/>\n  <asset>" << assets << "</asset>\n  <custom>" << custom
      << "</custom>\n  <worldbody>\n"
      << body << "\n  </worldbody>\n</mujoco>\n";
  return path;
}

Silhouette silhouetteOf(const cv::Mat& segmentation, int id) {
  Silhouette s;
  double sx = 0, sy = 0;
  for (int y = 0; y < segmentation.rows; ++y)
    for (int x = 0; x < segmentation.cols; ++x)
      if (segmentation.at<uint16_t>(y, x) == id) sx += x, sy += y, ++s.pixels;
  if (s.pixels == 0) return s;
  s.centroid = {sx / s.pixels, sy / s.pixels};
  const int row = static_cast<int>(std::lround(s.centroid.y));
  bool first = true;
  for (int x = 0; x < segmentation.cols; ++x)
    if (segmentation.at<uint16_t>(row, x) == id) {
      if (first) s.left_edge = {double(x), double(row)};
      first = false;
      s.right_edge = {double(x), double(row)};
    }
  return s;
}

int objectIdOf(const MujocoHead& head, const std::string& name) {
  for (const SceneObject& o : head.objects())
    if (o.name == name) return o.id;
  return -1;
}

}  // namespace smart::test
