#include "sim/walker_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/image_io.h"
#include "sim/scene_generator.h"

namespace smart {
namespace {

constexpr double kDeg = M_PI / 180.0;
// The torso's centre height (the body "person"); the eyes are at 1.2 m.
constexpr double kTorsoZ = 1.25;
// The side walls' distance from the head's axis: the walker starts inside them.
constexpr double kWallY = 4.0, kStartMaxY = 3.5;
constexpr double kKeyStepS = 0.5;

std::string num(double v) { return fmt::format("{:.4f}", v); }

std::string rgbText(const Eigen::Vector3d& c) {
  return fmt::format("{:.3f} {:.3f} {:.3f}", c.x(), c.y(), c.z());
}

// A saturated colour of hue h (0..1) at value v.
Eigen::Vector3d hueColour(double h, double v) {
  return v * Eigen::Vector3d(0.55 + 0.45 * std::cos(2 * M_PI * h),
                             0.55 + 0.45 * std::cos(2 * M_PI * (h - 1.0 / 3)),
                             0.55 + 0.45 * std::cos(2 * M_PI * (h - 2.0 / 3)));
}

struct Key {
  double t;
  Eigen::Vector2d p;
};

// Keys along the straight stretch from `from` (its key, at rest, already added) to `to`, where
// the walker rests again: it starts and stops in kKeyStepS each (half of what it would cover at
// speed: a key with a zero tangent to a key at full speed ramps the speed up linearly), and
// between them walks at speed through evenly spaced collinear keys. Just after the start's ramp
// the path is up to about 9 % faster than speed (the chord tangent there is 0.75 of it).
void addStretch(std::vector<Key>& keys, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                double speed) {
  const double length = (to - from).norm(), ramp = 0.5 * speed * kKeyStepS;
  const Eigen::Vector2d u = (to - from) / length;
  double t = keys.back().t, at = 0;
  auto key = [&](double dt, double advance) {
    t += dt;
    at += advance;
    keys.push_back({t, from + std::min(at, length) * u});
  };
  const double cruise = length - 2 * ramp;
  if (cruise < speed * kKeyStepS) {
    // Too short for a key step at speed: up to the middle and down again, each half in 2/3 of
    // its length over the speed (the speed then peaks at `speed`, two thirds of the way up).
    const double half_s = 2 * length / (3 * speed);
    key(half_s, 0.5 * length);
    key(half_s, 0.5 * length);
    return;
  }
  const int steps = static_cast<int>(std::ceil(cruise / (speed * kKeyStepS)));
  key(kKeyStepS, ramp);
  for (int k = 0; k < steps; ++k) key(cruise / steps / speed, cruise / steps);
  key(kKeyStepS, ramp);
}

// Where the crossing starts and where the walker stops (on its line x = cross_distance_m).
Eigen::Vector2d crossingAt(const WalkerSceneSpec& w, double side, double azimuth_deg) {
  const double d = w.cross_distance_m;
  return {d, side * d * std::tan(azimuth_deg * kDeg)};
}
Eigen::Vector2d startOf(const WalkerSceneSpec& w) {
  return crossingAt(w, w.start_side, w.start_azimuth_deg);
}
Eigen::Vector2d stopOf(const WalkerSceneSpec& w) {
  return crossingAt(w, -w.start_side, w.stop_azimuth_deg);
}

std::vector<Key> walkKeys(const WalkerSceneSpec& w) {
  const Eigen::Vector2d start = startOf(w), stop = stopOf(w);
  std::vector<Key> keys = {{0, start}};
  addStretch(keys, start, stop, w.cross_speed_m_s);
  keys.push_back({keys.back().t + w.stand_s, stop});  // the rest: a key at the same place
  addStretch(keys, stop, w.end, w.back_speed_m_s);
  return keys;
}

}  // namespace

WalkerSceneSpec drawWalkerScene(uint64_t seed) {
  std::mt19937_64 rng(seed * 7919 + 17);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  WalkerSceneSpec w;
  w.seed = seed;
  w.start_side = uniform(0, 1) < 0.5 ? 1 : -1;
  w.cross_distance_m = uniform(1.5, 4.0);
  w.cross_speed_m_s = uniform(0.5, 1.5);
  w.start_azimuth_deg =
      std::min(uniform(35, 45), std::atan(kStartMaxY / w.cross_distance_m) / kDeg);
  w.stop_azimuth_deg = uniform(5, 20);
  w.stand_s = uniform(1, 2);
  w.back_speed_m_s = uniform(0.5, 1.5);
  const double end_distance = uniform(1.5, 4.0), end_azimuth = w.start_side * uniform(5, 20);
  w.end = end_distance * Eigen::Vector2d(1, std::tan(end_azimuth * kDeg));
  w.walk_end_s = walkKeys(w).back().t;
  const Eigen::Vector2d middle = 0.5 * (stopOf(w) + w.end);  // of the way back
  w.occluder_azimuth_deg = std::atan2(middle.y(), middle.x()) / kDeg;
  return w;
}

std::string walkerSceneXml(const WalkerSceneSpec& w, const std::string& head_include) {
  // The look of the scene from its own stream: the walk's draw does not depend on it.
  std::mt19937_64 rng(w.seed * 104729 + 3);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  std::string trajectory;
  const std::vector<Key> keys = walkKeys(w);
  for (const Key& k : keys)
    trajectory += fmt::format("{}{} {} {} {}", trajectory.empty() ? "" : "; ", num(k.t),
                              num(k.p.x()), num(k.p.y()), num(kTorsoZ));
  const std::string shirt = rgbText(hueColour(uniform(0, 1), uniform(0.6, 0.95)));
  const std::string trousers = rgbText(hueColour(uniform(0, 1), uniform(0.15, 0.35)));
  const double skin_tone = uniform(0, 1);
  const std::string skin = rgbText(Eigen::Vector3d(0.95, 0.75, 0.6) * (0.45 + 0.5 * skin_tone));

  std::ostringstream x;
  x << "<!-- walker_" << w.seed << ": generated by smart (a walking person, docs/PURSUIT.md): "
    << fmt::format(
           "crosses {:.2f} m away at {:.2f} m/s from {:.0f} deg {} to {:.0f} deg, stands "
           "{:.1f} s, walks back at {:.2f} m/s to ({:.2f}, {:.2f}); the tall table object "
           "at {:.1f} deg -->\n",
           w.cross_distance_m, w.cross_speed_m_s, w.start_azimuth_deg,
           w.start_side > 0 ? "left" : "right", w.stop_azimuth_deg, w.stand_s, w.back_speed_m_s,
           w.end.x(), w.end.y(), w.occluder_azimuth_deg)
    << "<mujoco model=\"walker_" << w.seed << "\">\n"
    << "  <include file=\"" << head_include << "\"/>\n"
    << "  <custom>\n"
    << "    <text name=\"trajectory:person\" data=\"" << trajectory << "\"/>\n"
    << "    <text name=\"gait:person\" data=\"stride 1.4 hip 25 knee 40 arm 20\"/>\n"
    << "  </custom>\n"
    << "  <asset>\n"
    << "    <texture name=\"floor_tex\" type=\"2d\" builtin=\"checker\" rgb1=\"0.45 0.42 0.38\" "
       "rgb2=\"0.38 0.35 0.32\" width=\"256\" height=\"256\"/>\n"
    << "    <material name=\"floor_mat\" texture=\"floor_tex\" texrepeat=\"10 10\"/>\n"
    << "    <texture name=\"wood_tex\" type=\"cube\" builtin=\"flat\" rgb1=\"0.55 0.40 0.25\" "
       "width=\"128\" height=\"128\" mark=\"random\" random=\"0.15\" markrgb=\"0.45 0.30 "
       "0.18\"/>\n"
    << "    <material name=\"wood_mat\" texture=\"wood_tex\" specular=\"0.1\"/>\n"
    << "    <texture name=\"wall_tex\" type=\"2d\" builtin=\"flat\" rgb1=\"0.80 0.78 0.72\" "
       "width=\"64\" height=\"64\" mark=\"random\" random=\"0.04\" markrgb=\"0.7 0.7 0.65\"/>\n"
    << "    <material name=\"wall_mat\" texture=\"wall_tex\" texrepeat=\"6 6\"/>\n"
    << "  </asset>\n"
    << "  <default>\n"
    << "    <default class=\"limb\"><geom contype=\"0\" conaffinity=\"0\"/><joint type=\"hinge\" "
       "damping=\"1\"/></default>\n"
    << "  </default>\n"
    << "  <worldbody>\n"
    << "    <light name=\"ceiling\" pos=\"" << num(uniform(1, 2)) << " " << num(uniform(-1, 1))
    << " 3.2\" dir=\"0 0 -1\" diffuse=\"0.7 0.7 0.7\" castshadow=\"false\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"8 8 0.1\" material=\"floor_mat\"/>\n"
    << "    <geom name=\"back_wall\" type=\"box\" pos=\"4.6 0 1.5\" size=\"6 1.5 0.05\" "
       "xyaxes=\"0 1 0 0 0 1\" material=\"wall_mat\"/>\n"
    << "    <geom name=\"side_wall_right\" type=\"box\" pos=\"1.8 " << num(-kWallY)
    << " 1.5\" size=\"2.8 1.5 0.05\" xyaxes=\"1 0 0 0 0 1\" material=\"wall_mat\"/>\n"
    << "    <geom name=\"side_wall_left\" type=\"box\" pos=\"1.8 " << num(kWallY)
    << " 1.5\" size=\"2.8 1.5 0.05\" xyaxes=\"1 0 0 0 0 1\" material=\"wall_mat\"/>\n"
    << "    <body name=\"table_1\" pos=\"0.95 0 0.5\">\n"
    << "      <geom type=\"box\" size=\"0.45 0.7 0.02\" pos=\"0 0 0.48\" material=\"wood_mat\"/>\n"
    << "      <geom type=\"box\" size=\"0.025 0.025 0.24\" pos=\"0.4 0.65 0.23\" "
       "material=\"wood_mat\"/>\n"
    << "      <geom type=\"box\" size=\"0.025 0.025 0.24\" pos=\"0.4 -0.65 0.23\" "
       "material=\"wood_mat\"/>\n"
    << "    </body>\n";
  // The occluder: a tall cylinder on the table on the line of sight to the way back's middle.
  const double occluder_x = uniform(1.1, 1.3);
  const double occluder_y = occluder_x * std::tan(w.occluder_azimuth_deg * kDeg);
  const double half_height = uniform(0.18, 0.25);
  x << "    <body name=\"vase_tall\" pos=\"" << num(occluder_x) << " " << num(occluder_y) << " "
    << num(1.0 + half_height) << "\"><geom type=\"cylinder\" size=\"" << num(uniform(0.04, 0.06))
    << " " << num(half_height) << "\" rgba=\"" << rgbText(hueColour(uniform(0, 1), 0.9))
    << " 1\"/></body>\n";
  // Three small objects elsewhere on the table (not in front of the occluder).
  const char* kinds[] = {"mug", "fruit", "box"};
  for (int i = 0; i < 3; ++i) {
    double y = 0;
    do {
      y = uniform(-0.6, 0.6);
    } while (std::abs(y - occluder_y) < 0.15);
    const double ox = uniform(0.65, 1.15);
    const std::string rgba = rgbText(hueColour(uniform(0, 1), uniform(0.5, 0.95))) + " 1";
    x << "    <body name=\"" << kinds[i] << "_" << i << "\" pos=\"" << num(ox) << " " << num(y)
      << " ";
    if (i == 0)
      x << "1.045\"><geom type=\"cylinder\" size=\"0.035 0.045\" rgba=\"" << rgba << "\"/>";
    else if (i == 1)
      x << "1.04\"><geom type=\"sphere\" size=\"0.04\" rgba=\"" << rgba << "\"/>";
    else
      x << "1.05\"><geom type=\"box\" size=\"0.06 0.05 0.05\" rgba=\"" << rgba << "\"/>";
    x << "</body>\n";
  }
  // The walker: a figure of capsules, its torso the body "person" (the target point).
  auto limb = [&](const std::string& name, const std::string& joint, const std::string& pos,
                  const std::string& axis, double length, double radius, const std::string& rgb) {
    return fmt::format(
        "<body name=\"{0}\" pos=\"{1}\" childclass=\"limb\"><joint name=\"{2}\" axis=\"{3}\"/>"
        "<geom type=\"capsule\" fromto=\"0 0 0 0 0 {4}\" size=\"{5}\" rgba=\"{6} 1\"/>",
        name, pos, joint, axis, num(-length), num(radius), rgb);
  };
  x << "    <body name=\"person\" mocap=\"true\" pos=\"" << num(keys.front().p.x()) << " "
    << num(keys.front().p.y()) << " " << num(kTorsoZ) << "\">\n"
    << "      <geom name=\"torso\" type=\"capsule\" fromto=\"0 0 -0.22 0 0 0.18\" size=\"0.16\" "
       "rgba=\""
    << shirt << " 1\"/>\n"
    << "      <geom name=\"head\" type=\"sphere\" pos=\"0 0 0.42\" size=\"0.11\" rgba=\"" << skin
    << " 1\"/>\n";
  for (const char* side : {"l", "r"}) {
    const std::string s(side);
    const double y = s == "l" ? 0.09 : -0.09, arm_y = s == "l" ? 0.22 : -0.22;
    x << "      "
      << limb("person_thigh_" + s, "person_hip_" + s, "0 " + num(y) + " -0.32", "0 -1 0", 0.42,
              0.065, trousers)
      << limb("person_shin_" + s, "person_knee_" + s, "0 0 -0.42", "0 1 0", 0.40, 0.055, trousers)
      << "</body></body>\n"
      << "      "
      << limb("person_arm_" + s, "person_shoulder_" + s, "0 " + num(arm_y) + " 0.14", "0 -1 0",
              0.55, 0.045, shirt)
      << "</body>\n";
  }
  x << "    </body>\n  </worldbody>\n</mujoco>\n";
  return x.str();
}

void writeWalkerScene(const std::filesystem::path& file, const WalkerSceneSpec& spec) {
  writeTextAtomically(file, walkerSceneXml(spec, headIncludePathFor(file, headModelFile())));
}

}  // namespace smart
