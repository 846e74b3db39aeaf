// WalkerScene: a generated scene of issue 27's walking person, drawn from a seed: a figure of
// capsules with a gait crosses the room at 0.5-1.5 m/s and 1.5-4 m, stops, turns and walks on,
// past a table whose tall object hides it on the way back. Same seed, same text.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>

namespace smart {

// The walk of one generated scene, in the world frame (the head at the origin looking along +x).
struct WalkerSceneSpec {
  uint64_t seed = 1;
  // It comes in from start_side (+1: the head's left, -1: its right) at start_azimuth_deg, out
  // of the view, and crosses along x = cross_distance_m at cross_speed_m_s to stop_azimuth_deg on
  // the other side; stands stand_s; turns and walks at back_speed_m_s to `end` and stands there.
  int start_side = 1;
  double cross_distance_m = 2.5, cross_speed_m_s = 1.0;
  double start_azimuth_deg = 40, stop_azimuth_deg = 15;
  double stand_s = 1.5;
  double back_speed_m_s = 0.7;
  Eigen::Vector2d end = Eigen::Vector2d(3, 0);
  // The table's tall object (the occluder): on the line of sight to the middle of the way back.
  double occluder_azimuth_deg = 0;
  // When the walker reaches `end` (s): the trajectory's last key.
  double walk_end_s = 0;
};

// The walk drawn from seed: the crossing 1.5-4 m away at 0.5-1.5 m/s from 35-45 degrees to one
// side (within the room's walls) to 5-20 degrees on the other, 1-2 s standing, then 0.5-1.5 m/s
// back to 5-20 degrees on the first side at 1.5-4 m.
WalkerSceneSpec drawWalkerScene(uint64_t seed);

// The MJCF text: the room, a table with three objects and the occluder, and the walker (body
// "person": torso, head, legs and arms; shirt, trousers and skin colours from the seed), its
// trajectory keys every 0.5 s along each straight stretch (docs/PURSUIT.md, "Motion in
// scenes"). head_include: the head model's path from the scene file.
std::string walkerSceneXml(const WalkerSceneSpec& spec, const std::string& head_include);

// Writes the scene to file (atomically, the head model included by its path from there).
void writeWalkerScene(const std::filesystem::path& file, const WalkerSceneSpec& spec);

}  // namespace smart
