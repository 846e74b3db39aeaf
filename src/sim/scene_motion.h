// SceneMotion: objects that move on scripted trajectories. A scene makes a top-level mocap body
// move with a custom text "trajectory:BODY" of keyframes, moved to its place every physics step;
// "gait:BODY" makes such a body walk: it faces its way and swings its legs and arms with its pace.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

struct mjModel_;
struct mjData_;

namespace smart {

// A path through keyframes (t, position), t in seconds and strictly increasing. Between keyframes
// it is a cubic Hermite curve with Catmull-Rom tangents for uneven times (the tangent at a key is
// the chord from the key before to the key after, over their time apart): it passes through every
// key, and its position and velocity are continuous. A key at the position of the key before or
// after it is a rest: its tangent is zero, so the body stands still between the two exactly (a
// chord tangent would overshoot beside the rest). Before the first key and after the last the
// body rests there (one-sided tangents at the ends), unless it loops: then the path repeats with
// period t_last - t_first, the last key being where the first is, the tangents wrapping round.
class KeyframePath {
 public:
  struct Key {
    double t = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
  };

  // Throws SmartError (prefixed by `where`) for fewer than two keys, times not increasing, or a
  // loop whose last key is not at its first key's position.
  KeyframePath(std::vector<Key> keys, bool loop, const std::string& where = "trajectory");

  Eigen::Vector3d position(double t) const;
  Eigen::Vector3d velocity(double t) const;
  bool loops() const { return loop_; }
  const std::vector<Key>& keys() const { return keys_; }

 private:
  // The segment holding t (keys_[k] .. keys_[k+1]) and the local time there, after the loop's
  // wrap or the ends' clamp; false outside a non-looping path (resting).
  bool locate(double t, int& k, double& local) const;
  Eigen::Vector3d tangent(int k) const;  // dp/dt at key k

  std::vector<Key> keys_;
  bool loop_ = false;
};

// Parses a trajectory's data: "[loop] t x y z; t x y z; ..." (seconds, metres, world frame).
// Throws SmartError naming `where`, the item (1-based) and what was expected.
KeyframePath parseTrajectory(std::string_view data, const std::string& where);

// A walking figure's gait: "stride M hip DEG knee DEG arm DEG" (every pair optional, in any
// order): the length of one gait cycle (two steps, m) and the amplitudes of the hips' swing, the
// knees' bend and the shoulders' swing at full pace.
struct GaitSpec {
  double stride_m = 1.4;
  double hip_deg = 25, knee_deg = 40, arm_deg = 20;
};
// Throws SmartError naming `where` and the word for an unknown key, a missing or bad value.
GaitSpec parseGait(std::string_view data, const std::string& where);

// Every trajectory of a loaded model: bodies named by "trajectory:NAME" custom texts, each a
// top-level mocap body. Throws SmartError naming the file and the text for a text without a body
// name, a body that does not exist or is no mocap body, two texts for one body, or bad data.
//
// A "gait:NAME" text makes a mover walk (docs/PURSUIT.md):
//   - it faces its direction of travel (its frame's +x along the horizontal velocity; at rest,
//     the way it last went), turning about the world's z;
//   - its hinge joints NAME_hip_l, NAME_hip_r, NAME_knee_l, NAME_knee_r, NAME_shoulder_l and
//     NAME_shoulder_r follow a gait cycle whose phase is the distance walked over the stride, at
//     amplitudes that grow with the pace up to 0.5 m/s (standing, the limbs hang straight).
// Throws SmartError naming the text for a gait without a trajectory or a missing joint.
class SceneMotion {
 public:
  struct Mover {
    int body_id = -1;
    int mocap_id = -1;
    std::string name;
    KeyframePath path;
  };
  struct Walker {
    int mover = -1;  // index into movers()
    GaitSpec gait;
    // The joints' qpos and dof addresses: hip_l, hip_r, knee_l, knee_r, shoulder_l, shoulder_r.
    std::array<int, 6> qpos{}, dof{};
    // The distance walked and the heading (rad, unwrapped) every kTableStepS from the path's
    // first key, over one period of a loop or up to the last key.
    std::vector<double> distance, heading;
  };
  static constexpr double kTableStepS = 0.005;

  SceneMotion() = default;
  SceneMotion(const mjModel_* model, const std::filesystem::path& file);

  bool empty() const { return movers_.empty(); }
  const std::vector<Mover>& movers() const { return movers_; }
  const std::vector<Walker>& walkers() const { return walkers_; }
  // Sets each mover's mocap position at time t (its orientation is the model's, a walker's its
  // heading) and each walker's joints (positions, velocities zero).
  void apply(mjData_* data, double t) const;
  // A walker's distance walked (m) and heading (rad) at time t.
  double distanceAt(const Walker& w, double t) const;
  double headingAt(const Walker& w, double t) const;

 private:
  // The index into a walker's tables at time t, and the fraction to the next; the loops' whole
  // periods before t (their distance added by distanceAt).
  void tableIndex(const Walker& w, double t, int& i, double& frac, int& periods) const;
  std::vector<Mover> movers_;
  std::vector<Walker> walkers_;
};

}  // namespace smart
