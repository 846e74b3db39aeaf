// SceneMotion: objects that move on scripted trajectories. A scene makes a top-level mocap body
// move with a custom text "trajectory:BODY" of keyframes, moved to its place every physics step.
#pragma once

#include <Eigen/Core>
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
// key, and its position and velocity are continuous. Before the first key and after the last the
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

// Every trajectory of a loaded model: bodies named by "trajectory:NAME" custom texts, each a
// top-level mocap body. Throws SmartError naming the file and the text for a text without a body
// name, a body that does not exist or is no mocap body, two texts for one body, or bad data.
class SceneMotion {
 public:
  struct Mover {
    int body_id = -1;
    int mocap_id = -1;
    std::string name;
    KeyframePath path;
  };

  SceneMotion() = default;
  SceneMotion(const mjModel_* model, const std::filesystem::path& file);

  bool empty() const { return movers_.empty(); }
  const std::vector<Mover>& movers() const { return movers_; }
  // Sets each mover's mocap position at time t (its orientation is the model's).
  void apply(mjData_* data, double t) const;

 private:
  std::vector<Mover> movers_;
};

}  // namespace smart
