#include "sim/scene_motion.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include "core/error.h"

namespace smart {
namespace {

constexpr std::string_view kTrajectoryPrefix = "trajectory:";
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

SceneMotion::SceneMotion(const mjModel* m, const std::filesystem::path& file) {
  std::set<int> bodies;
  for (int i = 0; i < m->ntext; ++i) {
    const char* raw = mj_id2name(m, mjOBJ_TEXT, i);
    const std::string_view name = raw ? raw : "";
    if (!name.starts_with(kTrajectoryPrefix)) continue;
    const std::string where = fmt::format("{}: custom text '{}'", file.string(), name);
    const std::string body(trim(name.substr(kTrajectoryPrefix.size())));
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
    movers_.push_back(
        {b, m->body_mocapid[b], body, parseTrajectory(m->text_data + m->text_adr[i], where)});
  }
}

void SceneMotion::apply(mjData* d, double t) const {
  for (const Mover& mover : movers_) {
    const Eigen::Vector3d p = mover.path.position(t);
    for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mover.mocap_id + i] = p[i];
  }
}

}  // namespace smart
