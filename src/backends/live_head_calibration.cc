#include "backends/live_head_calibration.h"

#include <fmt/format.h>

#include "core/error.h"
#include "sim/calibration_board.h"
#include "sim/mujoco_head.h"

namespace smart {
namespace {

// The board square to the head, its centre at base_centre, facing the point between the eyes
// (head-base frame): where a person is asked to put it, and where the simulator puts it.
Eigen::Isometry3d boardOnMidline(const ChessboardSpec& board, const Eigen::Vector3d& centre,
                                 const Eigen::Vector3d& viewer) {
  return boardFacing(boardGeometry(board), centre, viewer, 0, 0, 0);
}

// The pair at the head's state once it is still: grabbed until no frame in flight shows the
// head still turning (a camera's latency), the encoders read with the last one.
HeadState grabStill(HeadBackend& head, StereoFrame& frame) {
  HeadState state = head.read();
  head.grab(frame);
  for (int i = 0; i < frame.frames_late; ++i) {
    state = head.read();
    head.grab(frame);
  }
  return state;
}

}  // namespace

HeadCalibrationResult calibrateHeadLive(Backend& backend, const StereoCalibration& calibration,
                                        const ChessboardSpec& board,
                                        const LiveHeadCalibrationOptions& options,
                                        const BoardPrompt& prompt, const CalibrationLog& log) {
  HeadBackend& head = *backend.head;
  const HeadKinematics& k = backend.kinematics;
  const Eigen::Vector3d mid = cyclopeanEye(k);
  const int views = static_cast<int>(options.distances_m.size());
  std::vector<HeadCalibrationView> found;
  StereoFrame frame;
  for (int i = 0; i < views; ++i) {
    const double d = options.distances_m[i];
    require(d > 0.1 && d < 10,
            fmt::format("--distances: {} m, expected 0.1 to 10 m from the eyes", d));
    const Eigen::Vector3d centre = mid + Eigen::Vector3d(d, 0, 0);
    HeadCalibrationView view;
    view.base_T_board = boardOnMidline(board, centre, mid);
    const JointVector q = eyesVergedOn(k, centre);
    std::string problem;
    const int attempts = backend.world ? 1 : std::max(1, options.attempts);
    for (int a = 0; a < attempts; ++a) {
      if (backend.world) {
        placeBoard(*backend.world, backend.world->worldTbase() * view.base_T_board);
      } else if (!prompt(i + 1, views, d, problem)) {
        throw SmartError(fmt::format("calibrate --head: stopped at view {} of {}; nothing written",
                                     i + 1, views));
      }
      head.placeAt(q);
      head.wait(options.settle_s);
      const HeadState state = grabStill(head, frame);
      require(frame.left.color.cols == calibration.image_width &&
                  frame.left.color.rows == calibration.image_height,
              fmt::format("calibrate --head: the head's images are {}x{}, the calibration is "
                          "for {}x{}",
                          frame.left.color.cols, frame.left.color.rows, calibration.image_width,
                          calibration.image_height));
      const auto left = findChessboard(frame.left.color, board);
      const auto right = findChessboard(frame.right.color, board);
      if (left && right) {
        view.encoder_angles = state.angles;
        view.corners = {*left, *right};
        break;
      }
      problem = left    ? "the board is not found in the right image"
                : right ? "the board is not found in the left image"
                        : "the board is found in neither image";
    }
    if (view.corners[0].empty()) {
      log(fmt::format("view {}/{} at {:.2f} m skipped: {}", i + 1, views, d, problem));
      continue;
    }
    found.push_back(std::move(view));
    log(fmt::format("view {}/{} at {:.2f} m: board seen by both eyes", i + 1, views, d));
  }
  require(found.size() >= 2, fmt::format("calibrate --head: the board was seen whole by both eyes "
                                         "at {} of {} distances, at least 2 are needed; nothing "
                                         "written",
                                         found.size(), views));
  return calibrateHead(calibration, k, board, found);
}

}  // namespace smart
