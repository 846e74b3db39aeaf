#include "eval/pursuit_eval.h"

#include <fmt/format.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "backends/backend_factory.h"
#include "controllers/observer_list.h"
#include "controllers/vergence_controller.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "eval/eval_outputs.h"
#include "eval/gnuplot.h"
#include "sim/mujoco_head.h"
#include "sim/scene_generator.h"
#include "sim/walker_scene.h"

namespace smart {
namespace {

constexpr double kDeg = M_PI / 180.0;
// The eyes' midpoint at the rest pose (models/smart_head.xml): the centre the generated motions
// are laid out about.
const Eigen::Vector3d kEyes(0.03, 0, 1.2);
constexpr double kBallRadius = 0.035;
constexpr int kKeysPerPeriod = 40;
// Both eyes within this of the target's centre: the target is held.
constexpr double kHeldWithinDeg = 1.0;
constexpr double kScoreAfterS = 1.0;  // after the acquisition

std::string num(double v) { return fmt::format("{:.5f}", v); }

std::string keyText(double t, const Eigen::Vector3d& p) {
  return fmt::format("{:.4f} {} {} {}", t, num(p.x()), num(p.y()), num(p.z()));
}

// The trajectory data of a trial: a loop of keyframes over one period of its motion.
std::string trajectoryData(const PursuitTrialSpec& s) {
  std::vector<std::string> keys;
  if (s.kind == "approach") {
    // From the middle of the range in to near_m, out to far_m and back to the middle, at
    // speed_m_s: keys every 0.25 s along the line (Catmull-Rom through evenly spaced collinear
    // keys moves at the constant speed between them), turning smoothly at the ends.
    const Eigen::Vector3d u(std::cos(s.direction_deg * kDeg), std::sin(s.direction_deg * kDeg), 0);
    const double span = s.far_m - s.near_m, period = 2 * span / s.speed_m_s;
    const int steps = std::max(8, static_cast<int>(std::ceil(period / 0.25)));
    for (int k = 0; k <= steps; ++k) {
      const double t = k * period / steps;
      // The distance travelled from the middle, folded onto the range (a triangle wave).
      const double phase = std::fmod(t * s.speed_m_s + 0.5 * span + span, 2 * span);  // 0..2 span
      const double from_near = phase <= span ? span - phase : phase - span;
      keys.push_back(keyText(t, kEyes + (s.near_m + from_near) * u));
    }
  } else {
    const double period = 1 / s.frequency_hz;
    for (int k = 0; k <= kKeysPerPeriod; ++k) {
      const double t = k * period / kKeysPerPeriod;
      const double a = s.amplitude_deg * kDeg * std::sin(2 * M_PI * k / kKeysPerPeriod);
      const Eigen::Vector3d d = s.kind == "sine_azimuth"
                                    ? Eigen::Vector3d(std::cos(a), std::sin(a), 0)
                                    : Eigen::Vector3d(std::cos(a), 0, std::sin(a));
      keys.push_back(keyText(t, kEyes + s.distance_m * d));
    }
  }
  std::string data = "loop";
  for (size_t i = 0; i < keys.size(); ++i) data += (i ? "; " : " ") + keys[i];
  return data;
}

double defaultDuration(const PursuitTrialSpec& s) {
  if (s.kind == "approach") return 1.5 + 2 * (s.far_m - s.near_m) / s.speed_m_s;
  return 1.5 + std::max(3.0, 2 / s.frequency_hz);
}

double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? NAN : std::sqrt(s / v.size());
}

double maxOf(const std::vector<double>& v) {
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}

nlohmann::json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

// Records each frame's ground truth of the target and the loop's pursuit events, times from
// t0 (the head's clock when the trial began: 0 in simulation, the firmware's uptime through it).
class TrialRecorder : public VergenceObserver {
 public:
  TrialRecorder(GroundTruth& truth, std::string target, PursuitTrialResult& out, double t0)
      : truth_(truth), target_(std::move(target)), out_(out), t0_(t0) {}

  void onPursuit(const PursuitEvent& p) override {
    // The pursued object is the one at the aim in the master's image: a watched object that
    // starts to move is pursued from wherever the eyes look then.
    const bool on_target = truth_.objectAt(p.master, p.position.x, p.position.y) == target_;
    switch (p.kind) {
      case PursuitEvent::Kind::Start:
        if (on_target) {
          ++out_.pursuits;
          if (std::isnan(out_.acquire_s)) out_.acquire_s = p.t - t0_;
        }
        pursuing_ = on_target;
        break;
      case PursuitEvent::Kind::CatchUp:
        if (pursuing_) catch_up_times_.push_back(p.t - t0_);
        break;
      case PursuitEvent::Kind::Lost:
        if (pursuing_) ++out_.losses;
        break;
      case PursuitEvent::Kind::End:
        pursuing_ = false;
        break;
      default:
        break;
    }
  }

  void onFrame(const FrameView& v) override {
    const auto t = truth_.objectTruth(target_);
    if (!t) return;
    out_.t.push_back(v.t - t0_);
    out_.target_az.push_back(t->azimuth_deg);
    out_.gaze_az.push_back(t->gaze_azimuth_deg);
    out_.target_el.push_back(t->elevation_deg);
    out_.gaze_el.push_back(t->gaze_elevation_deg);
    out_.error_l.push_back(t->pointing_error_deg[0]);
    out_.error_r.push_back(t->pointing_error_deg[1]);
    vergence_.push_back(t->vergence_error_deg);
    depth_share_.push_back(v.pursuing && std::isfinite(v.depth_m) ? v.depth_m / t->distance_m - 1
                                                                  : NAN);
  }

  // The scores over the frames recorded.
  void score(double duration_s) {
    PursuitTrialResult& r = out_;
    r.duration_s = duration_s;
    if (std::isnan(r.acquire_s)) return;
    std::vector<double> e[2], verg, depth, t, x, y;
    int after = 0, held = 0;
    r.longest_unheld_s = longestUnheldS(r.t, r.error_l, r.error_r, r.acquire_s);
    const bool elevation = r.spec.kind == "sine_elevation";
    for (size_t i = 0; i < r.t.size(); ++i) {
      if (r.t[i] < r.acquire_s) continue;
      ++after;
      held += r.error_l[i] < kHeldWithinDeg && r.error_r[i] < kHeldWithinDeg;
      if (r.t[i] < r.acquire_s + kScoreAfterS) continue;
      e[0].push_back(r.error_l[i]);
      e[1].push_back(r.error_r[i]);
      verg.push_back(vergence_[i]);
      if (std::isfinite(depth_share_[i])) depth.push_back(depth_share_[i]);
      t.push_back(r.t[i]);
      x.push_back(elevation ? r.target_el[i] : r.target_az[i]);
      y.push_back(elevation ? r.gaze_el[i] : r.gaze_az[i]);
    }
    r.held_share = after > 0 ? static_cast<double>(held) / after : 0;
    r.scored_frames = static_cast<int>(t.size());
    if (t.empty()) return;
    for (int k = 0; k < 2; ++k) {
      r.rms_error_deg[k] = rms(e[k]);
      r.max_error_deg[k] = maxOf(e[k]);
    }
    r.vergence_rms_deg = rms(verg);
    r.depth_rms_share = rms(depth);
    const double window = t.back() - t.front();
    int catch_ups = 0;
    for (double c : catch_up_times_) catch_ups += c >= t.front();
    r.catch_ups_per_s = window > 0 ? catch_ups / window : NAN;
    if (r.spec.frequency_hz > 0)
      gainAndPhase(t, x, y, r.spec.frequency_hz, r.gain, r.phase_lag_deg);
  }

 private:
  GroundTruth& truth_;
  std::string target_;
  PursuitTrialResult& out_;
  double t0_ = 0;
  bool pursuing_ = false;
  std::vector<double> vergence_, depth_share_, catch_up_times_;
};

}  // namespace

double longestUnheldS(const std::vector<double>& t, const std::vector<double>& error_l,
                      const std::vector<double>& error_r, double from_s) {
  double longest = 0, since = NAN;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from_s) continue;
    const bool held = error_l[i] < kHeldWithinDeg && error_r[i] < kHeldWithinDeg;
    // A stretch runs from its first frame not held to the next held one, or the last frame.
    if (held || i + 1 == t.size()) {
      if (std::isfinite(since)) longest = std::max(longest, t[i] - since);
      since = NAN;
    } else if (std::isnan(since)) {
      since = t[i];
    }
  }
  return longest;
}

PursuitTrialResult runPursuitTrial(const std::filesystem::path& scene, const PursuitTrialSpec& spec,
                                   const std::string& target, double duration_s,
                                   const PursuitEvalOptions& o) {
  Backend backend = makeBackend(evalBackendOptions(scene.string(), o.width, o.height, o.baseline_m,
                                                   o.camera, o.calibration, o.serial_port, o.baud));
  require(backend.truth != nullptr, "eval pursuit: " + scene.string() + " has no simulator");
  // A real head keeps its pose from one trial to the next: to the rest pose first, as every
  // simulated trial starts (the scene's clock starts at the first frame after it).
  if (!o.serial_port.empty())
    backend.head->placeAt(backend.head->limits().clamp(JointVector::Zero()));
  SaliencyParams saliency = o.saliency;
  saliency.model = parseSaliencyModel(o.model);
  VergenceController controller(*backend.head, backend.kinematics, o.params, saliency);
  PursuitTrialResult r;
  r.spec = spec;
  r.scene = scene.stem().string();
  r.target = target;
  TrialRecorder recorder(*backend.truth, target, r, backend.head->read().time);
  const RunSummary s = controller.runFor(duration_s, &recorder);
  backend.head->stop();
  recorder.score(duration_s);
  r.frames_per_wall_s = s.wall_s > 0 ? s.frames / s.wall_s : 0;
  return r;
}

namespace {

void plotTrial(const std::filesystem::path& png, const PursuitTrialResult& r) {
  const bool elevation = r.spec.kind == "sine_elevation";
  plotLines(
      png, r.t,
      {{"target", elevation ? r.target_el : r.target_az},
       {"gaze", elevation ? r.gaze_el : r.gaze_az},
       {"left eye error", r.error_l},
       {"right eye error", r.error_r}},
      {r.scene + ": " + r.target + (elevation ? " elevation" : " azimuth"), "t (s)", "degrees"});
}

}  // namespace

std::vector<PursuitTrialSpec> pursuitTrials(int seeds, uint64_t first_seed) {
  std::vector<PursuitTrialSpec> out;
  for (int i = 0; i < seeds; ++i) {
    const uint64_t seed = first_seed + i;
    std::mt19937_64 rng(seed);
    auto uniform = [&](double lo, double hi) {
      return std::uniform_real_distribution<double>(lo, hi)(rng);
    };
    int k = 0;
    auto add = [&](PursuitTrialSpec s) {
      s.seed = seed;
      s.textured = (k + i) % 2 == 1;
      s.name = fmt::format("pursuit_s{}_{}_{}", seed, k++, s.kind);
      out.push_back(s);
    };
    for (double f : {0.2, 0.5, 1.0}) {
      PursuitTrialSpec s;
      s.kind = "sine_azimuth";
      s.frequency_hz = f;
      s.amplitude_deg = std::min(15.0, 30.0 / (2 * M_PI * f)) * uniform(0.6, 1.0);
      s.distance_m = uniform(0.5, 2.5);
      add(s);
    }
    PursuitTrialSpec el;
    el.kind = "sine_elevation";
    el.frequency_hz = 0.5;
    el.amplitude_deg = 8 * uniform(0.6, 1.0);
    el.distance_m = uniform(0.8, 2.5);
    add(el);
    PursuitTrialSpec ap;
    ap.kind = "approach";
    ap.direction_deg = uniform(-10, 10);
    add(ap);
    out.back().textured = false;  // a plain ball: its blob's middle is its centre at any range
  }
  return out;
}

std::filesystem::path writePursuitScene(const std::filesystem::path& dir,
                                        const PursuitTrialSpec& trial) {
  const std::filesystem::path file = dir / (trial.name + ".xml");
  writeTextAtomically(file, pursuitSceneXml(trial, headIncludePathFor(file, headModelFile())));
  return file;
}

std::string pursuitSceneXml(const PursuitTrialSpec& s, const std::string& head_include) {
  std::mt19937_64 rng(s.seed * 1000 + std::hash<std::string>{}(s.name) % 1000);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const double hue = uniform(0, 1);
  // A saturated ball colour; the wall a pale grey with speckles, the floor a dull checker.
  const double r = 0.5 + 0.45 * std::cos(2 * M_PI * hue),
               g = 0.5 + 0.45 * std::cos(2 * M_PI * (hue - 1.0 / 3)),
               b = 0.5 + 0.45 * std::cos(2 * M_PI * (hue - 2.0 / 3));
  const std::string rgb = fmt::format("{:.3f} {:.3f} {:.3f}", r, g, b);
  std::ostringstream x;
  x << "<!-- " << s.name << ": generated by smart eval pursuit (" << s.kind << ") -->\n"
    << "<mujoco model=\"" << s.name << "\">\n"
    << "  <include file=\"" << head_include << "\"/>\n"
    << "  <custom>\n    <text name=\"trajectory:ball_target\" data=\"" << trajectoryData(s)
    << "\"/>\n  </custom>\n"
    << "  <asset>\n"
    << "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.55 0.7 0.9\" "
       "rgb2=\"0.9 0.9 0.95\" width=\"64\" height=\"64\"/>\n"
    << "    <texture name=\"floor_tex\" type=\"2d\" builtin=\"checker\" rgb1=\"0.42 0.42 0.40\" "
       "rgb2=\"0.36 0.36 0.34\" width=\"256\" height=\"256\"/>\n"
    << "    <material name=\"floor_mat\" texture=\"floor_tex\" texrepeat=\"10 10\"/>\n"
    << "    <texture name=\"wall_tex\" type=\"2d\" builtin=\"flat\" rgb1=\"0.7 0.72 0.75\" "
       "width=\"64\" height=\"64\" mark=\"random\" random=\"0.04\" markrgb=\"0.6 0.62 0.65\"/>\n"
    << "    <material name=\"wall_mat\" texture=\"wall_tex\" texrepeat=\"6 6\"/>\n";
  if (s.textured)
    x << "    <texture name=\"ball_tex\" type=\"cube\" builtin=\"checker\" rgb1=\"" << rgb
      << "\" rgb2=\"0.95 0.95 0.95\" width=\"64\" height=\"64\"/>\n"
      << "    <material name=\"ball_mat\" texture=\"ball_tex\"/>\n";
  x << "  </asset>\n  <worldbody>\n"
    << "    <light name=\"ceiling\" pos=\"1 0 4\" dir=\"0 0 -1\" diffuse=\"0.7 0.7 0.7\" "
       "castshadow=\"false\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"8 8 0.1\" material=\"floor_mat\"/>\n"
    << "    <geom name=\"back_wall\" type=\"box\" pos=\"5 0 1.5\" size=\"6 1.5 0.05\" "
       "xyaxes=\"0 1 0 0 0 1\" material=\"wall_mat\"/>\n"
    << "    <body name=\"ball_target\" mocap=\"true\" pos=\"" << num(kEyes.x() + 1) << " 0 "
    << num(kEyes.z()) << "\"><geom type=\"sphere\" size=\"" << kBallRadius << "\" "
    << (s.textured ? "material=\"ball_mat\"" : "rgba=\"" + rgb + " 1\"") << "/></body>\n";
  // A still box off to one side, beyond the motion: something else to look at.
  const double side = uniform(0, 1) < 0.5 ? -1 : 1;
  const double az = side * uniform(22, 28) * kDeg, d = uniform(1.5, 3.0);
  x << "    <body name=\"box_still\" pos=\"" << num(kEyes.x() + d * std::cos(az)) << " "
    << num(d * std::sin(az)) << " " << num(kEyes.z() - uniform(0.1, 0.3))
    << "\"><geom type=\"box\" size=\"0.07 0.07 0.07\" rgba=\"0.2 0.35 0.8 1\"/></body>\n"
    << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

void gainAndPhase(const std::vector<double>& t, const std::vector<double>& x,
                  const std::vector<double>& y, double frequency_hz, double& gain,
                  double& phase_lag_deg) {
  gain = phase_lag_deg = NAN;
  const size_t n = t.size();
  if (n < 4 || x.size() != n || y.size() != n) return;
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd bx(n), by(n);
  const double w = 2 * M_PI * frequency_hz;
  for (size_t i = 0; i < n; ++i) {
    a(i, 0) = std::sin(w * t[i]);
    a(i, 1) = std::cos(w * t[i]);
    a(i, 2) = 1;
    bx[i] = x[i];
    by[i] = y[i];
  }
  const Eigen::Vector3d cx = a.colPivHouseholderQr().solve(bx);
  const Eigen::Vector3d cy = a.colPivHouseholderQr().solve(by);
  // s sin + c cos = A sin(w t + phi), phi = atan2(c, s).
  const double ax = std::hypot(cx[0], cx[1]), ay = std::hypot(cy[0], cy[1]);
  if (ax <= 0) return;
  gain = ay / ax;
  phase_lag_deg =
      std::remainder(std::atan2(cx[1], cx[0]) - std::atan2(cy[1], cy[0]), 2 * M_PI) / kDeg;
}

void PursuitEvalOptions::validate() const {
  require(seeds >= 0 && seeds <= 1000, "eval pursuit: --seeds must be in [0, 1000]");
  require(seeds > 0 || !scenes.empty(), "eval pursuit: nothing to run (--seeds 0, no --scene)");
  require(walkers >= 0 && walkers <= 10, "eval pursuit: --walkers must be in [0, 10]");
  require(duration_s >= 0 && duration_s <= 3600, "eval pursuit: --duration must be in [0, 3600] s");
  require(scene_duration_s > 0 && scene_duration_s <= 3600,
          "eval pursuit: --scene-duration must be in (0, 3600] s");
}

nlohmann::json PursuitTrialResult::json() const {
  return {{"scene", scene},
          {"target", target},
          {"kind", spec.kind},
          {"frequency_hz", numberOrNull(spec.frequency_hz > 0 ? spec.frequency_hz : NAN)},
          {"amplitude_deg", numberOrNull(spec.amplitude_deg > 0 ? spec.amplitude_deg : NAN)},
          {"distance_m", numberOrNull(spec.distance_m > 0 ? spec.distance_m : NAN)},
          {"textured", spec.textured},
          {"duration_s", duration_s},
          {"acquire_s", numberOrNull(acquire_s)},
          {"held_share", held_share},
          {"longest_unheld_s", numberOrNull(longest_unheld_s)},
          {"rms_error_deg", {numberOrNull(rms_error_deg[0]), numberOrNull(rms_error_deg[1])}},
          {"max_error_deg", {numberOrNull(max_error_deg[0]), numberOrNull(max_error_deg[1])}},
          {"gain", numberOrNull(gain)},
          {"phase_lag_deg", numberOrNull(phase_lag_deg)},
          {"vergence_rms_deg", numberOrNull(vergence_rms_deg)},
          {"depth_rms_share", numberOrNull(depth_rms_share)},
          {"catch_ups_per_s", numberOrNull(catch_ups_per_s)},
          {"pursuits", pursuits},
          {"losses", losses},
          {"scored_frames", scored_frames},
          {"frames_per_wall_s", frames_per_wall_s}};
}

std::vector<std::string> pursuitTrialFailures(const PursuitTrialResult& r,
                                              const PursuitBars& bars) {
  std::vector<std::string> out;
  {
    auto fail = [&](const std::string& what) { out.push_back(r.scene + ": " + what); };
    if (std::isnan(r.acquire_s) || r.scored_frames == 0) {
      fail("the target was never pursued for a second");
      return out;
    }
    const double worst_rms = std::max(r.rms_error_deg[0], r.rms_error_deg[1]);
    const double worst_max = std::max(r.max_error_deg[0], r.max_error_deg[1]);
    if (r.spec.kind == "approach") {
      if (!(r.vergence_rms_deg <= bars.vergence_rms_deg))
        fail(
            fmt::format("vergence RMS {:.3f} deg > {}", r.vergence_rms_deg, bars.vergence_rms_deg));
      if (!(r.depth_rms_share <= bars.depth_rms_share))
        fail(fmt::format("depth RMS {:.1f} % > {:.0f} %", 100 * r.depth_rms_share,
                         100 * bars.depth_rms_share));
      return out;
    }
    if (r.spec.kind == "walk") {
      if (!(r.held_share >= bars.walk_held_share))
        fail(fmt::format("held {:.0f} % < {:.0f} %", 100 * r.held_share,
                         100 * bars.walk_held_share));
      if (!(worst_rms <= bars.walk_rms_deg))
        fail(fmt::format("RMS error {:.3f} deg > {}", worst_rms, bars.walk_rms_deg));
      if (!(r.longest_unheld_s <= bars.walk_reacquire_s))
        fail(fmt::format("not held for {:.2f} s in a row > {} s", r.longest_unheld_s,
                         bars.walk_reacquire_s));
      return out;
    }
    if (r.spec.kind.empty()) return out;  // a hand-made scene: reported, no bar
    if (!(worst_rms <= bars.rms_deg))
      fail(fmt::format("RMS error {:.3f} deg > {}", worst_rms, bars.rms_deg));
    if (!(worst_max <= bars.max_deg))
      fail(fmt::format("maximum error {:.3f} deg > {}", worst_max, bars.max_deg));
    if (!(r.gain >= bars.gain_low && r.gain <= bars.gain_high))
      fail(fmt::format("gain {:.3f} outside [{}, {}]", r.gain, bars.gain_low, bars.gain_high));
    if (std::abs(r.spec.frequency_hz - 0.5) < 1e-9 && !(r.phase_lag_deg <= bars.phase_lag_deg))
      fail(fmt::format("phase lag {:.2f} deg > {} at 0.5 Hz", r.phase_lag_deg, bars.phase_lag_deg));
  }
  return out;
}

std::vector<std::string> PursuitEvalResult::failures() const {
  std::vector<std::string> out;
  for (const PursuitTrialResult& r : trials)
    for (std::string& f : pursuitTrialFailures(r, bars)) out.push_back(std::move(f));
  return out;
}

bool PursuitEvalResult::passes() const { return failures().empty(); }

PursuitBars PursuitBars::throughTheFirmware() {
  PursuitBars b;
  b.rms_deg *= 2;
  b.max_deg *= 2;
  b.gain_low = 1 - 2 * (1 - b.gain_low);
  b.gain_high = 1 + 2 * (b.gain_high - 1);
  b.phase_lag_deg *= 2;
  b.vergence_rms_deg *= 2;
  b.depth_rms_share *= 2;
  b.walk_rms_deg *= 2;
  return b;
}

nlohmann::json PursuitEvalResult::json() const {
  nlohmann::json j;
  j["trials"] = nlohmann::json::array();
  for (const PursuitTrialResult& r : trials) j["trials"].push_back(r.json());
  j["bars"] = {{"rms_deg", bars.rms_deg},
               {"max_deg", bars.max_deg},
               {"gain", {bars.gain_low, bars.gain_high}},
               {"phase_lag_deg_at_0_5_hz", bars.phase_lag_deg},
               {"vergence_rms_deg", bars.vergence_rms_deg},
               {"depth_rms_share", bars.depth_rms_share},
               {"walk_held_share", bars.walk_held_share},
               {"walk_rms_deg", bars.walk_rms_deg},
               {"walk_reacquire_s", bars.walk_reacquire_s}};
  j["failures"] = failures();
  j["passes"] = passes();
  j["wall_s"] = wall_s;
  j["config"] = config;
  if (!serial_port.empty()) j["serial_port"] = serial_port;
  return j;
}

std::string PursuitEvalResult::markdown() const {
  std::ostringstream m;
  m << "# smart eval pursuit\n\n"
    << "Errors are the angle from each eye's line of sight to the target's centre (left / right), "
       "scored from one second after the target was first acquired; gain and phase lag of the "
       "gaze against the target at the motion's frequency (lag positive: the gaze behind).\n\n"
    << (serial_port.empty()
            ? std::string()
            : "The head: the firmware over " + serial_port +
                  ", each scene rendered at the angles and clock it reports; bars twice the "
                  "simulator's.\n\n")
    << "| trial | motion | acquired at | held | longest not held | RMS error, deg | max error, "
       "deg | gain | phase lag, deg | vergence RMS, deg | depth RMS | catch-ups/s | frames/s |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto f = [](double v, const char* spec = "{:.3f}") {
    return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : std::string("-");
  };
  for (const PursuitTrialResult& r : trials) {
    std::string motion = r.spec.kind.empty() ? "hand-made" : r.spec.kind;
    if (r.spec.frequency_hz > 0)
      motion += fmt::format(" {} Hz, {:.1f} deg at {:.2f} m", r.spec.frequency_hz,
                            r.spec.amplitude_deg, r.spec.distance_m);
    if (r.spec.kind == "approach")
      motion += fmt::format(" {}-{} m at {} m/s", r.spec.near_m, r.spec.far_m, r.spec.speed_m_s);
    if (r.spec.textured) motion += ", checkered";
    m << "| " << r.scene << " | " << motion << " | " << f(r.acquire_s, "{:.2f} s") << " | "
      << f(100 * r.held_share, "{:.0f} %") << " | " << f(r.longest_unheld_s, "{:.2f} s") << " | "
      << f(r.rms_error_deg[0]) << " / " << f(r.rms_error_deg[1]) << " | " << f(r.max_error_deg[0])
      << " / " << f(r.max_error_deg[1]) << " | " << f(r.gain) << " | "
      << f(r.phase_lag_deg, "{:.2f}") << " | " << f(r.vergence_rms_deg) << " | "
      << f(100 * r.depth_rms_share, "{:.2f} %") << " | " << f(r.catch_ups_per_s, "{:.2f}") << " | "
      << f(r.frames_per_wall_s, "{:.0f}") << " |\n";
  }
  m << "\nBars (issue 27): sines RMS <= " << bars.rms_deg << " deg, maximum <= " << bars.max_deg
    << " deg, gain " << bars.gain_low << "-" << bars.gain_high
    << ", phase lag <= " << bars.phase_lag_deg
    << " deg at 0.5 Hz; approach and recede: vergence RMS <= " << bars.vergence_rms_deg
    << " deg, depth within " << 100 * bars.depth_rms_share
    << " % RMS; a walking person: held >= " << 100 * bars.walk_held_share
    << " %, RMS <= " << bars.walk_rms_deg << " deg, held again within " << bars.walk_reacquire_s
    << " s after every loss (the longest stretch not held). Other hand-made scenes are reported "
       "without bars.\n\n";
  const auto failed = failures();
  if (failed.empty()) {
    m << "**Every trial passes its bars.**\n";
  } else {
    m << "**Failing:**\n\n";
    for (const std::string& s : failed) m << "- " << s << "\n";
  }
  return m.str();
}

PursuitEvalResult evaluatePursuit(
    const PursuitEvalOptions& o,
    const std::function<void(int, int, const std::string&)>& progress) {
  o.validate();
  namespace fs = std::filesystem;
  const auto wall0 = std::chrono::steady_clock::now();
  PursuitEvalResult result;
  result.config = o.config;
  result.serial_port = o.serial_port;
  if (!o.serial_port.empty()) result.bars = PursuitBars::throughTheFirmware();
  const fs::path scene_dir =
      o.out_dir.empty() ? fs::temp_directory_path() / fmt::format("smart-pursuit-{}", getpid())
                        : o.out_dir / "scenes";
  fs::create_directories(scene_dir);
  const std::vector<PursuitTrialSpec> trials = pursuitTrials(o.seeds, o.seed);
  const int walkers = o.seeds * o.walkers;
  const int n = static_cast<int>(trials.size() + walkers + o.scenes.size());
  int i = 0;
  for (const PursuitTrialSpec& spec : trials) {
    const fs::path file = writePursuitScene(scene_dir, spec);
    if (progress) progress(i, n, spec.name);
    result.trials.push_back(runPursuitTrial(
        file, spec, "ball_target", o.duration_s > 0 ? o.duration_s : defaultDuration(spec), o));
    ++i;
  }
  for (int k = 0; k < walkers; ++k) {
    // A generated walker: seeds 1000 apart per walker of a trial set, so the sets do not share.
    PursuitTrialSpec spec;
    spec.kind = "walk";
    spec.seed = o.seed + k / o.walkers + 1000 * (k % o.walkers);
    spec.name = fmt::format("walker_s{}", spec.seed);
    const WalkerSceneSpec walk = drawWalkerScene(spec.seed);
    const fs::path file = scene_dir / (spec.name + ".xml");
    writeWalkerScene(file, walk);
    if (progress) progress(i, n, spec.name);
    result.trials.push_back(runPursuitTrial(
        file, spec, "person", o.duration_s > 0 ? o.duration_s : walk.walk_end_s + 0.5, o));
    ++i;
  }
  for (const std::string& scene : o.scenes) {
    // A hand-made scene: its first mover is the target.
    std::string target;
    PursuitTrialSpec spec;
    {
      MujocoHead world(scene);
      require(!world.motion().empty(),
              "eval pursuit: " + scene + ": no moving body (a custom text trajectory:BODY)");
      target = world.motion().movers().front().name;
      // A walker (a gait on the first mover) is scored by the walking person's bars.
      for (const SceneMotion::Walker& w : world.motion().walkers())
        if (w.mover == 0) spec.kind = "walk";
    }
    if (progress) progress(i, n, fs::path(scene).stem().string());
    result.trials.push_back(runPursuitTrial(scene, spec, target, o.scene_duration_s, o));
    ++i;
  }
  if (o.out_dir.empty()) fs::remove_all(scene_dir);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!o.out_dir.empty()) {
    writeTextAtomically(o.out_dir / PursuitOutputs::summary, result.json().dump(2) + "\n");
    writeTextAtomically(o.out_dir / PursuitOutputs::results, result.markdown());
    if (o.plots) {
      fs::create_directories(o.out_dir / "plots");
      for (const PursuitTrialResult& r : result.trials)
        plotTrial(o.out_dir / "plots" / (r.scene + ".png"), r);
    }
  }
  return result;
}

}  // namespace smart
