#include "sim/scene_motion.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include "core/error.h"

namespace smart {
namespace {

constexpr std::string_view kTrajectoryPrefix = "trajectory:";
constexpr std::string_view kGaitPrefix = "gait:";
// A walker's limbs swing fully from this pace (m/s) on; slower, in proportion.
constexpr double kFullGaitSpeed = 0.5;
// Slower than this (m/s) a walker keeps the heading it had.
constexpr double kHeadingMinSpeed = 0.05;
constexpr std::array<std::string_view, 6> kGaitJoints = {"hip_l",  "hip_r",      "knee_l",
                                                         "knee_r", "shoulder_l", "shoulder_r"};
// A loop's last key must be at its first key's position within this (m).
constexpr double kLoopClosureM = 1e-6;

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// The whitespace-separated words of s.
std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

bool parseNumber(std::string_view word, double& value) {
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

}  // namespace

KeyframePath::KeyframePath(std::vector<Key> keys, bool loop, const std::string& where)
    : keys_(std::move(keys)), loop_(loop) {
  const size_t min_keys = loop_ ? 3 : 2;
  if (keys_.size() < min_keys)
    throw SmartError(fmt::format("{}: {} keyframes, expected at least {}{}", where, keys_.size(),
                                 min_keys, loop_ ? " for a loop" : ""));
  for (size_t k = 1; k < keys_.size(); ++k)
    if (!(keys_[k].t > keys_[k - 1].t))
      throw SmartError(
          fmt::format("{}: keyframe {} has t = {} s, expected later than keyframe {}'s {} s", where,
                      k + 1, keys_[k].t, k, keys_[k - 1].t));
  if (loop_ && (keys_.back().position - keys_.front().position).norm() > kLoopClosureM)
    throw SmartError(fmt::format(
        "{}: a loop's last keyframe ({} {} {}) must be at its first keyframe's position "
        "({} {} {})",
        where, keys_.back().position.x(), keys_.back().position.y(), keys_.back().position.z(),
        keys_.front().position.x(), keys_.front().position.y(), keys_.front().position.z()));
}

Eigen::Vector3d KeyframePath::tangent(int k) const {
  const int n = static_cast<int>(keys_.size());
  // A key where the body stands (at the position of the key before or after it): zero, so it
  // stands there exactly, without the overshoot a chord tangent gives next to a rest.
  auto same = [&](int a, int b) {
    return (keys_[a].position - keys_[b].position).norm() <= kLoopClosureM;
  };
  if ((k > 0 && same(k, k - 1)) || (k < n - 1 && same(k, k + 1))) return Eigen::Vector3d::Zero();
  if (k > 0 && k < n - 1)
    return (keys_[k + 1].position - keys_[k - 1].position) / (keys_[k + 1].t - keys_[k - 1].t);
  // The ends: at rest (position and velocity continuous with the rest before and after), or
  // across the loop's seam, where key n-1 is key 0.
  if (!loop_) return Eigen::Vector3d::Zero();
  const double dt = (keys_[1].t - keys_[0].t) + (keys_[n - 1].t - keys_[n - 2].t);
  return (keys_[1].position - keys_[n - 2].position) / dt;
}

bool KeyframePath::locate(double t, int& k, double& local) const {
  const double t0 = keys_.front().t, t1 = keys_.back().t;
  if (loop_) {
    t = t0 + std::fmod(t - t0, t1 - t0);
    if (t < t0) t += t1 - t0;
  } else if (t <= t0 || t >= t1) {
    return false;
  }
  // The last key at or before t (few keys: a linear scan beats the bookkeeping of a search).
  k = 0;
  while (k + 2 < static_cast<int>(keys_.size()) && keys_[k + 1].t <= t) ++k;
  local = t - keys_[k].t;
  return true;
}

Eigen::Vector3d KeyframePath::position(double t) const {
  int k = 0;
  double local = 0;
  if (!locate(t, k, local))
    return t <= keys_.front().t ? keys_.front().position : keys_.back().position;
  const double h = keys_[k + 1].t - keys_[k].t, s = local / h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * keys_[k].position + (s3 - 2 * s2 + s) * h * tangent(k) +
         (-2 * s3 + 3 * s2) * keys_[k + 1].position + (s3 - s2) * h * tangent(k + 1);
}

Eigen::Vector3d KeyframePath::velocity(double t) const {
  int k = 0;
  double local = 0;
  if (!locate(t, k, local)) return Eigen::Vector3d::Zero();
  const double h = keys_[k + 1].t - keys_[k].t, s = local / h;
  const double s2 = s * s;
  return ((6 * s2 - 6 * s) * keys_[k].position + (3 * s2 - 4 * s + 1) * h * tangent(k) +
          (-6 * s2 + 6 * s) * keys_[k + 1].position + (3 * s2 - 2 * s) * h * tangent(k + 1)) /
         h;
}

KeyframePath parseTrajectory(std::string_view data, const std::string& where) {
  std::vector<KeyframePath::Key> keys;
  bool loop = false;
  int item = 0;
  size_t begin = 0;
  while (begin <= data.size()) {
    size_t end = data.find(';', begin);
    if (end == std::string_view::npos) end = data.size();
    std::string_view text = trim(data.substr(begin, end - begin));
    begin = end + 1;
    ++item;
    if (item == 1 && text.starts_with("loop") &&
        (text.size() == 4 || std::isspace(static_cast<unsigned char>(text[4])))) {
      loop = true;
      text = trim(text.substr(4));
    }
    // A trailing ';' (or "loop;") leaves an empty last item: nothing to read.
    if (text.empty() && (end == data.size() || (item == 1 && loop))) continue;
    const std::vector<std::string_view> w = words(text);
    KeyframePath::Key key;
    double v[4];
    bool ok = w.size() == 4;
    for (size_t i = 0; ok && i < 4; ++i) ok = parseNumber(w[i], v[i]);
    if (!ok)
      throw SmartError(fmt::format(
          "{}: keyframe {} is \"{}\", expected four finite numbers \"t x y z\" (seconds, "
          "metres; keyframes separated by ';', an optional leading word 'loop')",
          where, item, text));
    if (v[0] < 0)
      throw SmartError(
          fmt::format("{}: keyframe {} has t = {} s, expected t >= 0", where, item, v[0]));
    key.t = v[0];
    key.position = {v[1], v[2], v[3]};
    keys.push_back(key);
  }
  return KeyframePath(std::move(keys), loop, where);
}

GaitSpec parseGait(std::string_view data, const std::string& where) {
  GaitSpec g;
  const std::vector<std::string_view> w = words(data);
  for (size_t i = 0; i < w.size(); i += 2) {
    double* value = w[i] == "stride" ? &g.stride_m
                    : w[i] == "hip"  ? &g.hip_deg
                    : w[i] == "knee" ? &g.knee_deg
                    : w[i] == "arm"  ? &g.arm_deg
                                     : nullptr;
    if (!value)
      throw SmartError(fmt::format(
          "{}: unknown key '{}', expected \"stride M hip DEG knee DEG arm DEG\" (pairs optional)",
          where, w[i]));
    if (i + 1 >= w.size() || !parseNumber(w[i + 1], *value))
      throw SmartError(fmt::format("{}: '{}' needs a finite number after it", where, w[i]));
    if (*value < 0 || (value == &g.stride_m && *value <= 0))
      throw SmartError(fmt::format("{}: '{}' is {}, expected {}", where, w[i], *value,
                                   value == &g.stride_m ? "> 0 m" : ">= 0 degrees"));
  }
  return g;
}

// Calls f(body, where, data) for each custom text named "PREFIX BODY": the body's name (trimmed),
// the text for error messages (file and text name), its data.
template <typename F>
void forEachText(const mjModel* m, std::string_view prefix, const std::filesystem::path& file,
                 F&& f) {
  for (int i = 0; i < m->ntext; ++i) {
    const char* raw = mj_id2name(m, mjOBJ_TEXT, i);
    const std::string_view name = raw ? raw : "";
    if (!name.starts_with(prefix)) continue;
    f(std::string(trim(name.substr(prefix.size()))),
      fmt::format("{}: custom text '{}'", file.string(), name),
      std::string_view(m->text_data + m->text_adr[i]));
  }
}

SceneMotion::SceneMotion(const mjModel* m, const std::filesystem::path& file) {
  std::set<int> bodies;
  forEachText(m, kTrajectoryPrefix, file,
              [&](const std::string& body, const std::string& where, std::string_view data) {
                if (body.empty())
                  throw SmartError(where +
                                   ": names no body, expected \"trajectory:BODY\" with the name of "
                                   "the mocap body that moves");
                const int b = mj_name2id(m, mjOBJ_BODY, body.c_str());
                if (b < 0) throw SmartError(where + ": no body named '" + body + "'");
                if (m->body_mocapid[b] < 0 || m->body_parentid[b] != 0)
                  throw SmartError(where + ": body '" + body +
                                   "' must be a top-level mocap body (<body mocap=\"true\"> in the "
                                   "worldbody) to follow a trajectory");
                if (!bodies.insert(b).second)
                  throw SmartError(where + ": body '" + body + "' already has a trajectory");
                movers_.push_back({b, m->body_mocapid[b], body, parseTrajectory(data, where)});
              });
  forEachText(
      m, kGaitPrefix, file,
      [&](const std::string& body, const std::string& where, std::string_view data) {
        Walker w;
        for (size_t k = 0; k < movers_.size(); ++k)
          if (movers_[k].name == body) w.mover = static_cast<int>(k);
        if (w.mover < 0)
          throw SmartError(
              where + ": '" + body +
              "' has no trajectory (a gait walks a body along its \"trajectory:" + body + "\")");
        w.gait = parseGait(data, where);
        for (size_t j = 0; j < kGaitJoints.size(); ++j) {
          const std::string joint = body + "_" + std::string(kGaitJoints[j]);
          const int id = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
          if (id < 0 || m->jnt_type[id] != mjJNT_HINGE)
            throw SmartError(where + ": the walker needs a hinge joint named '" + joint + "'");
          w.qpos[j] = m->jnt_qposadr[id];
          w.dof[j] = m->jnt_dofadr[id];
        }
        // The tables: the distance walked (the trapezoid rule on the speed) and the heading.
        const KeyframePath& path = movers_[w.mover].path;
        const double t0 = path.keys().front().t, t1 = path.keys().back().t;
        const int n = static_cast<int>(std::ceil((t1 - t0) / kTableStepS)) + 1;
        double heading = NAN, speed_before = 0, walked = 0;
        for (int k = 0; k < n; ++k) {
          const Eigen::Vector3d v = path.velocity(t0 + k * kTableStepS);
          const double speed = v.norm(), ground = std::hypot(v.x(), v.y());
          if (k > 0) walked += 0.5 * (speed + speed_before) * kTableStepS;
          speed_before = speed;
          if (ground > kHeadingMinSpeed) {
            const double h = std::atan2(v.y(), v.x());
            heading = std::isnan(heading) ? h : heading + std::remainder(h - heading, 2 * M_PI);
          }
          w.distance.push_back(walked);
          w.heading.push_back(heading);
        }
        // Before it first moves it faces the way it will go.
        const auto moving = std::find_if(w.heading.begin(), w.heading.end(),
                                         [](double h) { return !std::isnan(h); });
        const double first = moving == w.heading.end() ? 0.0 : *moving;
        for (double& h : w.heading)
          if (std::isnan(h)) h = first;
        walkers_.push_back(std::move(w));
      });
}

void SceneMotion::tableIndex(const Walker& w, double t, int& i, double& frac, int& periods) const {
  const KeyframePath& path = movers_[w.mover].path;
  const double t0 = path.keys().front().t, t1 = path.keys().back().t;
  periods = 0;
  if (path.loops()) {
    const double period = t1 - t0;
    periods = static_cast<int>(std::floor((t - t0) / period));
    t -= periods * period;
  }
  const double x = std::clamp((t - t0) / kTableStepS, 0.0, double(w.distance.size() - 1));
  i = std::min(static_cast<int>(x), static_cast<int>(w.distance.size()) - 2);
  frac = x - i;
}

double SceneMotion::distanceAt(const Walker& w, double t) const {
  int i = 0, periods = 0;
  double frac = 0;
  tableIndex(w, t, i, frac, periods);
  return periods * w.distance.back() + w.distance[i] + frac * (w.distance[i + 1] - w.distance[i]);
}

double SceneMotion::headingAt(const Walker& w, double t) const {
  int i = 0, periods = 0;
  double frac = 0;
  tableIndex(w, t, i, frac, periods);
  return w.heading[i] + frac * (w.heading[i + 1] - w.heading[i]);
}

void SceneMotion::apply(mjData* d, double t) const {
  for (const Mover& mover : movers_) {
    const Eigen::Vector3d p = mover.path.position(t);
    for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mover.mocap_id + i] = p[i];
  }
  constexpr double kRad = M_PI / 180;
  for (const Walker& w : walkers_) {
    const Mover& mover = movers_[w.mover];
    const double yaw = headingAt(w, t);
    double* q = d->mocap_quat + 4 * mover.mocap_id;
    q[0] = std::cos(0.5 * yaw);
    q[1] = q[2] = 0;
    q[3] = std::sin(0.5 * yaw);
    // The gait cycle: the left leg forward at phase pi/2; the knee of the leg that swings
    // forward bends; each arm swings against its leg.
    const double phase = 2 * M_PI * distanceAt(w, t) / w.gait.stride_m;
    const double a = std::min(1.0, mover.path.velocity(t).norm() / kFullGaitSpeed);
    const double swing = a * std::sin(phase), bend = a * std::cos(phase);
    const double hip = w.gait.hip_deg * kRad, knee = w.gait.knee_deg * kRad;
    const double arm = w.gait.arm_deg * kRad;
    const double angles[6] = {
        hip * swing,  -hip * swing, knee * std::max(0.0, bend), knee * std::max(0.0, -bend),
        -arm * swing, arm * swing};
    for (int j = 0; j < 6; ++j) {
      d->qpos[w.qpos[j]] = angles[j];
      d->qvel[w.dof[j]] = 0;
    }
  }
}

}  // namespace smart
