// CalibrationBoard: a chessboard added to a scene for calibration in the simulator: a white plate
// with black squares as geoms (exact edges, no texture mapping), on a mocap body placed at will.
// In: a scene file and the board's corners and square size. Out: the scene with the board in it.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <string>

#include "calibration/chessboard.h"
#include "sim/mujoco_head.h"

namespace smart {

struct BoardGeometry {
  int inner_cols = 9, inner_rows = 6;  // inner corners, OpenCV's pattern size
  double square_m = 0.03;
};

// The board of a chessboard spec (its inner corners and square side).
BoardGeometry boardGeometry(const ChessboardSpec& board);

// Writes, into dir, a copy of scene whose file paths are re-rooted to dir, with the board
// added (body "calibration_board", far behind the head until placed). Returns the new file.
// Throws SmartError naming the scene when it cannot be read or has no <mujoco> root.
std::filesystem::path writeSceneWithBoard(const std::filesystem::path& scene,
                                          const BoardGeometry& board,
                                          const std::filesystem::path& dir);

// A copy of a scene with the board (writeSceneWithBoard) in a private temporary folder, which
// goes with this object.
class SceneWithBoard {
 public:
  SceneWithBoard(const std::filesystem::path& scene, const BoardGeometry& board);
  ~SceneWithBoard();
  SceneWithBoard(const SceneWithBoard&) = delete;
  SceneWithBoard& operator=(const SceneWithBoard&) = delete;
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path folder_, file_;
};

// Places the board: board_T is the board frame in the world: origin at the first inner corner,
// x along the rows of corners (inner_cols), y along the columns (inner_rows), z into the board
// (its face looks along -z), as OpenCV's object points. Kinematics recomputed.
void placeBoard(MujocoHead& head, const Eigen::Isometry3d& world_T_board);

// The world pose that puts the board's centre at `centre` (world), facing the point `viewer`,
// turned by yaw, pitch (about the board's own y and x axes) and roll (about its normal), radians.
Eigen::Isometry3d boardFacing(const BoardGeometry& board, const Eigen::Vector3d& centre,
                              const Eigen::Vector3d& viewer, double yaw, double pitch, double roll);

}  // namespace smart
