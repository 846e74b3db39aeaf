// SceneGenerator: writes cluttered MJCF scenes around the SMART head from a seed: varied shapes,
// colours and textures at 0.3 to 3 m in the head's field of view, including frontoparallel cards
// (flat targets facing the head, plain or textured). Same seed and options, same text.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace smart {

inline constexpr const char* kTargetClass = "lips";

struct SceneGeneratorOptions {
  uint64_t seed = 1;
  int objects = 8;           // how many objects, 1..64
  double min_depth_m = 0.3;  // distance from the head along its forward axis
  double max_depth_m = 3.0;
  double card_fraction = 0.3;  // share of objects that are frontoparallel cards
  // Half angles of the region the objects are placed in (rad); about the 50x38 degree view.
  double max_azimuth_rad = 0.36;
  double max_elevation_rad = 0.27;
  // Table 2 scenes: when set, object 1 is a "lips" target (kTargetClass: a flattened ellipsoid,
  // wide and low, facing the head, plain muted red) and the others are the usual distractors,
  // none of that class. The target has the distractors' sizes, so it is seldom the most salient.
  bool one_target = false;
  // A background that competes for attention (Table 1 scenes): a lower back wall with sky above
  // it (a horizon), contrasting checkered wall and floor colours, and one or two pillars that
  // belong to the world (segmentation id 0: background, not objects). Drawn from its own random
  // stream, so the objects are those of the plain scene of the same seed.
  bool busy_background = false;
  // Path written into <include file=...>: relative to the scene file's folder.
  std::string head_include = "../models/smart_head.xml";
};

// The MJCF text of one generated scene. Throws SmartError for options out of range.
std::string generateScene(const SceneGeneratorOptions& options);

// The include path of the head model as seen from a scene written to scene_file.
std::string headIncludePathFor(const std::filesystem::path& scene_file,
                               const std::filesystem::path& head_model_file);

}  // namespace smart
