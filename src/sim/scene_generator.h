// SceneGenerator: writes cluttered MJCF scenes around the SMART head from a seed: varied shapes,
// colours and textures at 0.3 to 3 m in the head's field of view, including frontoparallel cards
// (flat targets facing the head, plain or textured). Same seed and options, same text.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace smart {

struct SceneGeneratorOptions {
  uint64_t seed = 1;
  int objects = 8;             // how many objects, 1..64
  double min_depth_m = 0.3;    // distance from the head along its forward axis
  double max_depth_m = 3.0;
  double card_fraction = 0.3;  // share of objects that are frontoparallel cards
  // Half angles of the region the objects are placed in (rad); about the 50x38 degree view.
  double max_azimuth_rad = 0.36;
  double max_elevation_rad = 0.27;
  // Path written into <include file=...>: relative to the scene file's folder.
  std::string head_include = "../models/smart_head.xml";
};

// The MJCF text of one generated scene. Throws SmartError for options out of range.
std::string generateScene(const SceneGeneratorOptions& options);

// The include path of the head model as seen from a scene written to scene_file.
std::string headIncludePathFor(const std::filesystem::path& scene_file,
                               const std::filesystem::path& head_model_file);

}  // namespace smart
