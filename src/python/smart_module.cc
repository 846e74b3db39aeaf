// The Python module smart._smart (pybind11): the simulated head (MuJoCo physics, EGL rendering)
// and the bottom-up saliency map, images as NumPy arrays that share the C++ buffers.
//
// Arrays out: a cv::Mat is handed to NumPy without a copy, kept alive by a capsule that holds a
// reference to it; the head renders each frame into fresh buffers, so an array from an earlier
// frame never changes under the caller. Arrays in: a C-contiguous uint8 array is wrapped as a
// cv::Mat header for the call, no copy. SmartError becomes smart.SmartError (a RuntimeError) with
// the same one-line message; a wrong dtype, shape or size is a ValueError.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "attention/memory_file.h"
#include "attention/preference_modulator.h"
#include "attention/scan_path_training.h"
#include "backends/backend_factory.h"
#include "calibration/calibration_file.h"
#include "calibration/stereo_calibration.h"
#include "config/smart_config.h"
#include "controllers/vergence_controller.h"
#include "core/error.h"
#include "core/image_io.h"
#include "eval/attention_eval.h"
#include "eval/popout_eval.h"
#include "eval/preference_eval.h"
#include "eval/run_log.h"
#include "eval/vergence_eval.h"
#include "head/head_joints.h"
#include "saliency/saliency_map_builder.h"
#include "saliency/scan_path.h"
#include "sim/mujoco_head.h"
#include "sim/sim_head.h"
#include "sim/simulator_ground_truth.h"
#include "sim/stereo_renderer.h"
#include "stereo/fixed_pair.h"

namespace py = pybind11;

namespace smart::python {
namespace {

// A NumPy array over m's pixels (no copy): rows first, then columns, then channels.
py::array arrayOf(const cv::Mat& m) {
  if (m.empty()) return py::array();
  require(m.isContinuous(), "internal: a non-continuous image cannot be shared with NumPy");
  auto* owner = new cv::Mat(m);  // a reference: the pixels live until the capsule goes
  py::capsule keep(owner, [](void* p) { delete static_cast<cv::Mat*>(p); });
  std::vector<py::ssize_t> shape = {m.rows, m.cols};
  if (m.channels() > 1) shape.push_back(m.channels());
  const py::ssize_t item = static_cast<py::ssize_t>(m.elemSize1());
  std::vector<py::ssize_t> strides = {static_cast<py::ssize_t>(m.step[0]),
                                      static_cast<py::ssize_t>(m.elemSize())};
  if (m.channels() > 1) strides.push_back(item);
  py::dtype dtype;
  switch (m.depth()) {
    case CV_8U:
      dtype = py::dtype::of<uint8_t>();
      break;
    case CV_16U:
      dtype = py::dtype::of<uint16_t>();
      break;
    case CV_32F:
      dtype = py::dtype::of<float>();
      break;
    case CV_64F:
      dtype = py::dtype::of<double>();
      break;
    default:
      throw SmartError("internal: no NumPy dtype for OpenCV depth " + std::to_string(m.depth()));
  }
  return py::array(dtype, shape, strides, m.data, keep);
}

// A cv::Mat header over a uint8 image array (H x W x 3 BGR, or H x W grey), no copy. `what` names
// the argument in errors.
cv::Mat imageOf(const py::array& a, const char* what) {
  if (!py::isinstance<py::array_t<uint8_t>>(a) || a.dtype().kind() != 'u' || a.itemsize() != 1)
    throw py::value_error(std::string(what) + ": expected a uint8 array, got dtype " +
                          std::string(py::str(a.dtype())));
  if (a.ndim() != 2 && !(a.ndim() == 3 && a.shape(2) == 3))
    throw py::value_error(std::string(what) + ": expected shape (H, W, 3) or (H, W), got " +
                          std::string(py::str(py::tuple(py::cast(
                              std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))));
  if (!(a.flags() & py::array::c_style))
    throw py::value_error(std::string(what) +
                          ": expected a C-contiguous array (numpy.ascontiguousarray)");
  const int rows = static_cast<int>(a.shape(0)), cols = static_cast<int>(a.shape(1));
  return cv::Mat(rows, cols, a.ndim() == 3 ? CV_8UC3 : CV_8UC1, const_cast<void*>(a.data()));
}

JointVector jointsOf(const std::vector<double>& v, const char* what) {
  if (v.size() != static_cast<size_t>(kHeadJointCount))
    throw py::value_error(std::string(what) + ": expected 4 values (neck_pan, neck_tilt, " +
                          "left_eye_pan, right_eye_pan), got " + std::to_string(v.size()));
  for (double x : v)
    if (!std::isfinite(x)) throw py::value_error(std::string(what) + ": values must be finite");
  return JointVector(v[0], v[1], v[2], v[3]);
}

// The configuration of issue 9 from a dict (as JSON text) or a file; empty: the defaults.
SmartConfig configOf(const std::string& json_text, const std::string& file) {
  if (!file.empty()) return loadConfig(file);
  if (json_text.empty()) return SmartConfig{};
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    throw SmartError(std::string("config: ") + e.what());
  }
  return configFromJson(j, "config");
}

// The head renders through an EGL context, which is current on the thread that made it only: a
// render from another Python thread would read a framebuffer nothing was drawn into, and the
// physics would race with a render that released the GIL. So a head (and a closed loop) belongs
// to the thread that made it.
class RenderThread {
 public:
  void check(const char* what) const {
    if (std::this_thread::get_id() != owner_)
      throw SmartError(std::string(what) +
                       ": called from another thread than the one that made it; its EGL "
                       "context renders on that thread only (make one per thread)");
  }

 private:
  std::thread::id owner_ = std::this_thread::get_id();
};

py::dict cameraDict(const EyeImage& eye) {
  py::dict d;
  d["width"] = eye.camera.width;
  d["height"] = eye.camera.height;
  d["fx"] = eye.camera.fx;
  d["fy"] = eye.camera.fy;
  d["cx"] = eye.camera.cx;
  d["cy"] = eye.camera.cy;
  Eigen::Matrix4d pose = eye.world_T_camera.matrix();
  d["world_T_camera"] = pose;
  return d;
}

// The simulated head: smart.Head (docs/PYTHON.md).
class PyHead {
 public:
  PyHead(const std::string& scene, int width, int height, double baseline,
         const std::string& camera, const std::vector<std::string>& channels,
         const std::string& config_json, const std::string& config_file)
      : config_(configOf(config_json, config_file)) {
    SimHeadOptions o;
    o.scene = scene;
    o.width = width > 0 ? width : config_.camera.width;
    o.height = height > 0 ? height : config_.camera.height;
    o.baseline_m = baseline > 0 ? baseline : config_.head.baseline_m;
    o.camera = camera.empty() ? config_.camera.model : loadCameraModel(camera);
    o.channels = 0;
    for (const std::string& c : channels) {
      if (c == "color")
        o.channels |= kRenderColor;
      else if (c == "depth")
        o.channels |= kRenderDepth;
      else if (c == "segmentation")
        o.channels |= kRenderSegmentation;
      else
        throw py::value_error("channels: expected 'color', 'depth' or 'segmentation', got '" + c +
                              "'");
    }
    if (!(o.channels & kRenderColor))
      throw py::value_error("channels: 'color' is required (the eyes' images)");
    head_ = std::make_unique<SimHead>(o);
    truth_ = std::make_unique<SimulatorGroundTruth>(head_->mujoco(), head_->cameras());
  }

  // Ground truth at the current pose (what the evaluations score with; a controller never sees
  // it): the fixation (object under the left axis, its depth, vergence and pointing errors).
  py::dict fixationTruth() {
    thread_.check("Head.fixation_truth");
    const FixationTruth t = truth_->fixation();
    py::dict d;
    d["object"] = t.object;
    d["class"] = t.object_class;
    d["depth_m"] = t.depth_m;
    d["vergence_error_deg"] = t.vergence_error_deg;
    d["pointing_error_deg"] = std::vector<double>{t.pointing_error_deg[0], t.pointing_error_deg[1]};
    return d;
  }
  std::string objectOnAxis(const std::string& eye) {
    thread_.check("Head.object_on_axis");
    return truth_->objectOnAxis(eyeOf(eye));
  }
  std::string objectAt(const std::string& eye, double x, double y) {
    thread_.check("Head.object_at");
    const Eye e = eyeOf(eye);
    if (!(x >= 0 && y >= 0 && x < width() && y < height()))
      throw py::value_error("x, y: expected a pixel inside the " + std::to_string(width()) + "x" +
                            std::to_string(height()) + " image");
    return truth_->objectAt(e, x, y);
  }
  bool objectInView(const std::string& eye, const std::string& object) {
    thread_.check("Head.object_in_view");
    return truth_->objectInView(eyeOf(eye), object);
  }

  py::dict state() {
    thread_.check("Head.state");
    const HeadState s = head_->read();
    py::dict d;
    d["angles"] = std::vector<double>(s.angles.data(), s.angles.data() + kHeadJointCount);
    d["velocities"] =
        std::vector<double>(s.velocities.data(), s.velocities.data() + kHeadJointCount);
    d["counts"] = std::vector<long>(s.counts.data(), s.counts.data() + kHeadJointCount);
    d["time"] = head_->mujoco().time();
    return d;
  }

  void command(const std::vector<double>& targets) {
    thread_.check("Head.command");
    head_->write(jointsOf(targets, "targets"));
  }
  void place(const std::vector<double>& angles) {
    thread_.check("Head.place");
    head_->setPose(jointsOf(angles, "angles"));
  }
  void step(double seconds) {
    thread_.check("Head.step");
    if (!(seconds >= 0) || !std::isfinite(seconds))
      throw py::value_error("seconds: expected a finite value >= 0, got " +
                            std::to_string(seconds));
    py::gil_scoped_release release;
    head_->wait(seconds);
  }

  // Both eyes: {"left": {"color", "depth", "segmentation", "camera"}, "right": ..., "time"}.
  py::dict render() {
    thread_.check("Head.render");
    // Fresh buffers each frame: arrays handed out before keep their pixels.
    frame_ = StereoFrame{};
    {
      py::gil_scoped_release release;
      head_->grab(frame_);
    }
    py::dict out;
    for (Eye e : {Eye::Left, Eye::Right}) {
      const EyeImage& eye = frame_.eye(e);
      py::dict d;
      d["color"] = arrayOf(eye.color);
      d["depth"] = arrayOf(eye.depth);
      d["segmentation"] = arrayOf(eye.segmentation);
      d["camera"] = cameraDict(eye);
      out[py::str(std::string(kEyeNames[static_cast<int>(e)]))] = d;
    }
    out["time"] = frame_.time;
    return out;
  }

  std::vector<std::string> objects() const {
    std::vector<std::string> names;
    for (const SceneObject& o : head_->mujoco().objects()) names.push_back(o.name);
    return names;
  }
  // (segmentation id, name) of every object of the scene.
  std::vector<std::pair<int, std::string>> objectIds() const {
    std::vector<std::pair<int, std::string>> ids;
    for (const SceneObject& o : head_->mujoco().objects()) ids.emplace_back(o.id, o.name);
    return ids;
  }
  int width() const { return head_->cameras().width(); }
  int height() const { return head_->cameras().height(); }
  double baseline() const { return head_->baseline(); }
  std::vector<double> lowerLimits() const {
    const JointLimits l = head_->limits();
    return {l.lower.data(), l.lower.data() + kHeadJointCount};
  }
  std::vector<double> velocityLimits() const {
    const JointLimits l = head_->limits();
    return {l.velocity.data(), l.velocity.data() + kHeadJointCount};
  }
  std::vector<double> upperLimits() const {
    const JointLimits l = head_->limits();
    return {l.upper.data(), l.upper.data() + kHeadJointCount};
  }

 private:
  static Eye eyeOf(const std::string& eye) {
    if (eye == "left") return Eye::Left;
    if (eye == "right") return Eye::Right;
    throw py::value_error("eye: expected 'left' or 'right', got '" + eye + "'");
  }

  SmartConfig config_;
  std::unique_ptr<SimHead> head_;
  std::unique_ptr<SimulatorGroundTruth> truth_;
  StereoFrame frame_;
  RenderThread thread_;
};

py::dict resonanceDict(const Resonance& r) {
  py::dict d;
  d["category"] = r.category;  // -1: no resonance
  d["choice"] = r.choice;      // Eq. 2
  d["match"] = r.match;        // Eq. 3
  d["recruited"] = r.recruited;
  return d;
}

Supervision supervisionOf(const std::string& decision) {
  if (decision == "prefer") return Supervision::Prefer;
  if (decision == "refuse") return Supervision::Refuse;
  throw py::value_error("decision: expected 'prefer' or 'refuse', got '" + decision + "'");
}

// The top-down memory of preferred and refused regions (fuzzy ART, section 2.3): smart.Memory.
class PyMemory {
 public:
  PyMemory(const std::string& path, const std::string& config_json, const std::string& config_file)
      : config_(configOf(config_json, config_file)),
        memory_(path.empty() ? PreferenceMemory(saliencyFeatureLayout(), config_.memory.art,
                                                config_.memory.gain)
                             : loadPreferenceMemory(path, saliencyFeatureLayout())) {
    memory_.setGainParams(config_.memory.gain);
  }

  // Learns the region of the scan path's IOR radius around (x, y) of image as preferred or
  // refused, as `smart view`'s training keys do; the resonance (Eqs. 2-4).
  py::dict trainAt(const py::array& image, double x, double y, const std::string& decision) {
    const Supervision s = supervisionOf(decision);
    const PreferenceInput& input = inputAt(image, x, y);
    return resonanceDict(memory_.train(asVector(input), s));
  }

  // What both memories answer for the region around (x, y), and the gain it gets on the SM.
  py::dict judgeAt(const py::array& image, double x, double y) {
    const PreferenceInput& input = inputAt(image, x, y);
    HierarchicalArt::QueryBuffers buffers = memory_.makeBuffers();
    const PreferenceVerdict v = memory_.judge(asVector(input), buffers);
    py::dict d;
    d["preferred"] = resonanceDict(v.preferred);
    d["refused"] = resonanceDict(v.refused);
    d["gain"] = memory_.gain(v);
    return d;
  }

  void save(const std::string& path) const { savePreferenceMemory(path, memory_); }
  int preferredCategories() const { return memory_.preferred().categoryCount(); }
  int refusedCategories() const { return memory_.refused().categoryCount(); }
  const PreferenceMemory& memory() const { return memory_; }
  const SmartConfig& config() const { return config_; }

 private:
  const PreferenceInput& inputAt(const py::array& image, double x, double y) {
    const cv::Mat img = imageOf(image, "image");
    if (!(x >= 0 && y >= 0 && x < img.cols && y < img.rows))
      throw py::value_error("x, y: expected a point inside the " + std::to_string(img.cols) + "x" +
                            std::to_string(img.rows) + " image");
    SaliencyMaps maps;
    SaliencyMapBuilder(config_.saliency).compute(img, maps);
    preferenceInputAt(maps, config_.saliency.scan_path, {x, y}, input_);
    return input_;
  }

  SmartConfig config_;
  PreferenceMemory memory_;
  PreferenceInput input_{};
};

// smart.saliency_map: the maps and scan path of one image, as `smart saliency` computes them;
// with a memory, the scan path it modulates (`smart saliency --memory`).
py::dict saliencyMap(const py::array& image, const std::string& model, int regions,
                     const std::string& filters, const std::string& config_json,
                     const std::string& config_file, const PyMemory* memory) {
  const cv::Mat img = imageOf(image, "image");
  if (img.rows < kMinSaliencyImageSide || img.cols < kMinSaliencyImageSide)
    throw py::value_error("image: expected at least " + std::to_string(kMinSaliencyImageSide) +
                          " pixels a side, got " + std::to_string(img.cols) + "x" +
                          std::to_string(img.rows));
  if (regions < 0 || regions > 1000)
    throw py::value_error("regions: expected 0..1000, got " + std::to_string(regions));
  SmartConfig config = configOf(config_json, config_file);
  if (!model.empty()) config.saliency.model = parseSaliencyModel(model);
  if (!filters.empty()) config.saliency.ica_filter_file = filters;
  SaliencyMaps maps;
  std::vector<AttendedRegion> path;
  {
    // Without the GIL, unless a memory is read: another thread could train it meanwhile.
    std::optional<py::gil_scoped_release> release;
    if (!memory) release.emplace();
    SaliencyMapBuilder builder(config.saliency);
    builder.compute(img, maps);
    std::optional<PreferenceModulator> modulator;
    if (memory) modulator.emplace(memory->memory());
    path = computeScanPath(maps, regions, config.saliency.scan_path,
                           modulator ? &*modulator : nullptr);
  }
  py::list region_list;
  for (const AttendedRegion& r : path) {
    py::dict d;
    d["rank"] = r.rank;
    d["x"] = r.x;
    d["y"] = r.y;
    d["radius"] = r.radius;
    d["saliency"] = r.saliency;
    region_list.append(d);
  }
  py::dict out;
  out["I"] = arrayOf(maps.intensity);
  out["C"] = arrayOf(maps.color);
  out["O"] = arrayOf(maps.orientation);
  out["S"] = arrayOf(maps.symmetry);
  out["SM"] = arrayOf(maps.saliency);
  out["model"] = std::string(saliencyModelName(config.saliency.model));
  out["regions"] = region_list;
  return out;
}

// Lines of the run log (JSON text) as Python dicts.
py::list dictsOf(const std::vector<std::string>& lines) {
  const py::object loads = py::module_::import("json").attr("loads");
  py::list out;
  for (const std::string& line : lines) out.append(loads(line));
  return out;
}

// The closed loop on the simulated head: smart.ClosedLoop (docs/PYTHON.md). Its events are the
// lines `smart run --log` writes (RunLog), as dicts.
class PyClosedLoop {
 public:
  PyClosedLoop(const std::string& scene, int width, int height, const std::string& camera,
               const std::string& model, uint64_t seed, const std::string& config_json,
               const std::string& config_file)
      : config_(configOf(config_json, config_file)) {
    BackendOptions o;
    o.scene = scene;
    o.width = width > 0 ? width : config_.camera.width;
    o.height = height > 0 ? height : config_.camera.height;
    o.baseline = config_.head.baseline_m;
    o.camera = camera.empty() ? config_.camera.model : loadCameraModel(camera);
    if (!model.empty()) config_.saliency.model = parseSaliencyModel(model);
    backend_ = makeBackend(o);
    if (seed != 0) backend_.head->placeAt(seededStartPose(seed));
    log_ = std::make_unique<RunLog>("", backend_.truth.get(), scene);
    log_->setLineSink([this](const nlohmann::json& j) { pending_.push_back(j.dump()); });
    controller_ = std::make_unique<VergenceController>(*backend_.head, backend_.kinematics,
                                                       config_.vergence, config_.saliency);
  }

  // One control frame; the events it made (fixations, rejections), oldest first.
  py::list step() {
    thread_.check("ClosedLoop.step");
    {
      py::gil_scoped_release release;
      controller_->step(log_.get());
    }
    return takeEvents();
  }

  // Until `fixations` fixations or max_frames frames (0: 40 per fixation, as smart run):
  // {"events": [...], "summary": {...}}.
  py::dict run(int fixations, int max_frames) {
    if (fixations < 1) throw py::value_error("fixations: expected at least 1");
    if (max_frames < 0) throw py::value_error("max_frames: expected 0 or more");
    thread_.check("ClosedLoop.run");
    RunSummary s;
    {
      py::gil_scoped_release release;
      s = controller_->run(fixations, max_frames > 0 ? max_frames : 40 * fixations, log_.get());
    }
    py::dict out;
    out["events"] = takeEvents();
    out["summary"] = dictsOf({RunLog::summaryJson(s).dump()})[0];
    return out;
  }

  py::dict summary() const {
    return dictsOf({RunLog::summaryJson(controller_->summary()).dump()})[0];
  }
  void reset() { controller_->reset(); }
  std::vector<double> angles() {
    const JointVector q = backend_.head->read().angles;
    return {q.data(), q.data() + kHeadJointCount};
  }

 private:
  py::list takeEvents() {
    py::list events = dictsOf(pending_);
    pending_.clear();
    return events;
  }

  SmartConfig config_;
  Backend backend_;
  std::unique_ptr<RunLog> log_;
  std::unique_ptr<VergenceController> controller_;
  std::vector<std::string> pending_;  // lines since the last step, as JSON text
  RenderThread thread_;
};

// A Python progress callback for the C++ evaluations (called with the GIL taken). Make it while
// holding the GIL: it keeps a reference to progress.
template <class... Args>
std::function<void(Args...)> progressOf(const py::object& progress) {
  return [progress](Args... args) {
    if (progress.is_none()) return;
    py::gil_scoped_acquire acquire;
    progress(args...);
  };
}

// An evaluation run without the GIL (its progress callback takes it back); its JSON as a dict.
template <class Run>
py::dict jsonResultOf(Run&& run) {
  std::string result;
  {
    py::gil_scoped_release release;
    result = run().dump();
  }
  return dictsOf({result})[0];
}

// smart.eval_vergence: `smart eval vergence` as a function; its summary.json as a dict.
py::dict evalVergence(int scenes, uint64_t seed, int fixations, int max_frames,
                      const std::vector<std::string>& scene_files, const std::string& model,
                      const std::string& camera, const std::string& config_json,
                      const std::string& config_file, const std::string& out,
                      const py::object& progress) {
  if (scenes < 0) throw py::value_error("scenes: expected 0 or more");
  if (fixations < 1) throw py::value_error("fixations: expected at least 1");
  if (max_frames < 1) throw py::value_error("max_frames: expected at least 1");
  SmartConfig config = configOf(config_json, config_file);
  VergenceEvalOptions o;
  o.generated_scenes = scenes;
  o.seed = seed;
  o.fixations_per_scene = fixations;
  o.max_frames_per_scene = max_frames;
  for (const std::string& f : scene_files) o.extra_scenes.emplace_back(f);
  if (!o.extra_scenes.empty()) {  // as --scene: only these
    o.include_hand_made = false;
    o.generated_scenes = 0;
  }
  o.width = config.camera.width;
  o.height = config.camera.height;
  o.baseline_m = config.head.baseline_m;
  o.camera = camera.empty() ? config.camera.model : loadCameraModel(camera);
  config.camera.model = o.camera;
  if (!model.empty()) config.saliency.model = parseSaliencyModel(model);
  o.model = std::string(saliencyModelName(config.saliency.model));
  o.params = config.vergence;
  o.saliency = config.saliency;
  o.config = configJson(config);
  o.out_dir = out;
  const auto report = progressOf<int, int, const std::string&>(progress);
  return jsonResultOf([&] {
    return evaluateVergence(o, [&](int i, int n, const std::string& scene,
                                   const VergenceMetrics&) { report(i, n, scene); })
        .json();
  });
}

// smart.stereo_landmarks: `smart stereo`'s landmarks of a fixed pair of photographs.
py::dict stereoLandmarks(const py::array& left_image, const py::array& right_image, double baseline,
                         double hfov, int landmarks, const std::string& calibration,
                         const std::string& model, const std::string& config_json,
                         const std::string& config_file) {
  cv::Mat left = imageOf(left_image, "left").clone(), right = imageOf(right_image, "right").clone();
  if (left.type() != CV_8UC3 || right.type() != CV_8UC3)
    throw py::value_error("left, right: expected (H, W, 3) BGR images");
  if (left.size() != right.size())
    throw py::value_error("left, right: a stereo pair has one size, got " +
                          std::to_string(left.cols) + "x" + std::to_string(left.rows) + " and " +
                          std::to_string(right.cols) + "x" + std::to_string(right.rows));
  if (landmarks < 1) throw py::value_error("landmarks: expected at least 1");
  SmartConfig config = configOf(config_json, config_file);
  if (!model.empty()) config.saliency.model = parseSaliencyModel(model);
  FixedPairOptions o;  // the configuration's keys, as smart stereo takes them
  o.baseline_m = baseline > 0 ? baseline : config.head.baseline_m;
  o.hfov_deg = hfov;
  o.landmarks = landmarks;
  o.landmark = config.vergence.landmark;
  o.search_regions = config.vergence.search.regions;
  o.object_window_ior_radii = config.vergence.aim.object_window_ior_radii;
  FixedPairResult r;
  {
    py::gil_scoped_release release;
    if (!calibration.empty()) {
      const StereoCalibration c = readCalibration(calibration);
      requireImageSize(c, left.cols, left.rows, calibration);
      const RectifiedPair rectified = rectifyPhotographPair(c, left, right);
      o.baseline_m = rectified.baseline_m;
      o.hfov_deg = rectified.hfov_deg;
    }
    r = findFixedPairLandmarks(left, right, o, config.saliency);
  }
  py::list list;
  for (size_t i = 0; i < r.landmarks.size(); ++i) {
    const StereoLandmark& l = r.landmarks[i].landmark;
    py::dict d;
    d["index"] = i;
    d["master"] = std::string(kEyeNames[static_cast<int>(l.master)]);
    d["left"] = std::vector<double>{l.position[0].x, l.position[0].y};
    d["right"] = std::vector<double>{l.position[1].x, l.position[1].y};
    d["disparity_px"] = r.landmarks[i].disparity_px;
    d["depth_m"] = l.point.depth_m;
    d["z_m"] = r.landmarks[i].z_m;
    d["ncc"] = l.ncc;
    d["saliency"] = l.saliency;
    d["stereo_saliency"] = l.stereo_saliency;
    list.append(d);
  }
  py::dict out;
  out["width"] = left.cols;
  out["height"] = left.rows;
  out["baseline_m"] = o.baseline_m;
  out["hfov_deg"] = o.hfov_deg;
  out["focal_px"] = r.camera.fx;
  out["landmarks"] = list;
  out["rejected_candidates"] = r.rejected.size();
  return out;
}

// What the three paper evaluations share: the camera model (a preset or file over the
// configuration's), the calibration recorded in the configuration, the output folder.
template <class Options>
void commonEvalOptions(Options& o, SmartConfig& config, const std::string& camera,
                       const std::string& calibration, const std::string& out) {
  if (!camera.empty()) config.camera.model = loadCameraModel(camera);
  o.camera = config.camera.model;
  o.calibration = calibration;
  o.out_dir = out;
}

nlohmann::json withCalibration(nlohmann::json config, const std::string& calibration) {
  // What the images were rectified through, with the configuration they were made under.
  if (!calibration.empty()) config["calibration_file"] = calibration;
  return config;
}

// smart.eval_table1: `smart eval table1` (Table 1, object-preferable attention) as a function.
py::dict evalTable1(int images, uint64_t seed, int objects, const std::vector<std::string>& models,
                    bool busy_background, const std::string& camera, const std::string& calibration,
                    const std::string& config_json, const std::string& config_file,
                    const std::string& out, const py::object& progress) {
  SmartConfig config = configOf(config_json, config_file);
  Table1Options o;
  o.images = images;
  o.seed = seed;
  o.objects = objects;
  if (!models.empty()) o.models = models;
  o.busy_background = busy_background;
  commonEvalOptions(o, config, camera, calibration, out);
  o.ica_filters = config.saliency.ica_filter_file;
  o.figure_gate = config.saliency.symmetry_figure_gate;
  o.ior_shape = config.saliency.scan_path.ior_shape;
  o.saliency = config.saliency;
  o.config = withCalibration(configJson(config), calibration);
  o.validate();
  const auto report = progressOf<int, int>(progress);  // made with the GIL: it holds progress
  return jsonResultOf([&] { return evaluateObjectPreference(o, report).json(); });
}

// smart.eval_table2: `smart eval table2` (Table 2, the preferred target first) as a function.
py::dict evalTable2(int train, int test, uint64_t seed, int objects, int train_regions,
                    double preference_margin, const std::string& model, const std::string& camera,
                    const std::string& calibration, const std::string& config_json,
                    const std::string& config_file, const std::string& out,
                    const py::object& progress) {
  SmartConfig config = configOf(config_json, config_file);
  Table2Options o;
  o.train = train;
  o.test = test;
  o.seed = seed;
  o.objects = objects;
  o.train_regions = train_regions;
  commonEvalOptions(o, config, camera, calibration, out);
  const ScanPathParams& sp = config.saliency.scan_path;
  o.modulation_retries = sp.max_modulation_retries;
  o.modulation_candidates = sp.modulation_candidates;
  o.recognition_vigilance = config.memory.gain.recognition_vigilance;
  // As --preference-margin, which smart eval table2 always sets (0 by default).
  o.preference_margin = preference_margin;
  config.memory.gain.preference_margin = preference_margin;
  // As --model, which smart eval table2 always sets (Table2Options' default when not given).
  config.saliency.model = parseSaliencyModel(model.empty() ? o.model : model);
  o.model = std::string(saliencyModelName(config.saliency.model));
  o.saliency = config.saliency;
  o.art = config.memory.art;
  o.gain = config.memory.gain;
  o.config = withCalibration(configJson(config), calibration);
  o.validate();
  const auto report = progressOf<const std::string&, int, int>(progress);
  return jsonResultOf([&] { return evaluatePreference(o, report).json(); });
}

// smart.eval_popout: `smart eval popout` (Fig. 14, near objects pop out) as a function.
py::dict evalPopout(int scenes, uint64_t seed, int objects, int fixations, const std::string& model,
                    const std::string& camera, const std::string& calibration,
                    const std::string& config_json, const std::string& config_file,
                    const std::string& out, const py::object& progress) {
  SmartConfig config = configOf(config_json, config_file);
  PopoutOptions o;
  o.scenes = scenes;
  o.seed = seed;
  o.objects = objects;
  o.fixations = fixations;
  commonEvalOptions(o, config, camera, calibration, out);
  o.width = config.camera.width;
  o.height = config.camera.height;
  o.baseline_m = config.head.baseline_m;
  if (!model.empty()) config.saliency.model = parseSaliencyModel(model);
  o.tau_m = config.vergence.landmark.tau_m;
  o.master_regions = config.vergence.landmark.master_regions;
  o.model = std::string(saliencyModelName(config.saliency.model));
  o.params = config.vergence;
  o.saliency = config.saliency;
  o.config = withCalibration(configJson(config), calibration);
  o.validate();
  const auto report = progressOf<const std::string&, int, int>(progress);
  return jsonResultOf([&] { return evaluatePopout(o, report).json(); });
}

// smart.read_image: an image file as smart reads it (BGR, 8 bits), e.g. `smart render`'s PNGs.
py::array readImage(const std::string& path) {
  return arrayOf(readColorImage(path, kMinSaliencyImageSide, kMaxSaliencyImagePixels));
}

}  // namespace
}  // namespace smart::python

PYBIND11_MODULE(_smart, m) {
  using namespace smart::python;
  m.doc() = "SMART: active stereo vision with a stereo saliency map (C++ core, docs/PYTHON.md)";
  py::register_exception<smart::SmartError>(m, "SmartError", PyExc_RuntimeError);

  py::class_<PyHead>(m, "Head",
                     "The simulated SMART head: MuJoCo physics, both eyes rendered by EGL")
      .def(py::init<const std::string&, int, int, double, const std::string&,
                    const std::vector<std::string>&, const std::string&, const std::string&>(),
           py::arg("scene"), py::arg("width") = 0, py::arg("height") = 0, py::arg("baseline") = 0.0,
           py::arg("camera") = "",
           py::arg("channels") = std::vector<std::string>{"color", "depth", "segmentation"},
           py::arg("config_json") = "", py::arg("config_file") = "")
      .def("state", &PyHead::state, "Joint angles, velocities (rad, rad/s), encoder counts, time")
      .def("command", &PyHead::command, py::arg("targets"),
           "Joint position targets (rad), slewed at the velocity limits as the firmware does")
      .def("place", &PyHead::place, py::arg("angles"), "Puts the joints at angles, at rest")
      .def("step", &PyHead::step, py::arg("seconds"), "Advances the physics by seconds")
      .def("render", &PyHead::render,
           "Both eyes: colour (H, W, 3) uint8 BGR, depth (H, W) float32 metres along the optical "
           "axis, segmentation (H, W) uint16 object ids; top row first")
      .def("fixation_truth", &PyHead::fixationTruth,
           "Ground truth at the current pose: object under the left axis, its depth, the "
           "vergence and pointing errors (degrees)")
      .def("object_on_axis", &PyHead::objectOnAxis, py::arg("eye"))
      .def("object_at", &PyHead::objectAt, py::arg("eye"), py::arg("x"), py::arg("y"))
      .def("object_in_view", &PyHead::objectInView, py::arg("eye"), py::arg("object"))
      .def_property_readonly("objects", &PyHead::objects)
      .def_property_readonly("object_ids", &PyHead::objectIds,
                             "(segmentation id, name) of every object")
      .def_property_readonly("width", &PyHead::width)
      .def_property_readonly("height", &PyHead::height)
      .def_property_readonly("baseline", &PyHead::baseline)
      .def_property_readonly("lower_limits", &PyHead::lowerLimits)
      .def_property_readonly("upper_limits", &PyHead::upperLimits)
      .def_property_readonly("velocity_limits", &PyHead::velocityLimits);

  py::class_<PyClosedLoop>(m, "ClosedLoop",
                           "The closed loop of sections 2.4 and 3 on the simulated head, frame by "
                           "frame; events as smart run --log writes them")
      .def(py::init<const std::string&, int, int, const std::string&, const std::string&, uint64_t,
                    const std::string&, const std::string&>(),
           py::arg("scene"), py::arg("width") = 0, py::arg("height") = 0, py::arg("camera") = "",
           py::arg("model") = "", py::arg("seed") = 0, py::arg("config_json") = "",
           py::arg("config_file") = "")
      .def("step", &PyClosedLoop::step, "One control frame; returns its events")
      .def("run", &PyClosedLoop::run, py::arg("fixations") = 5, py::arg("max_frames") = 0)
      .def("summary", &PyClosedLoop::summary)
      .def("reset", &PyClosedLoop::reset)
      .def_property_readonly("angles", &PyClosedLoop::angles);

  m.def("eval_vergence", &evalVergence, py::arg("scenes") = 20, py::arg("seed") = 1,
        py::arg("fixations") = 5, py::arg("max_frames") = 500,
        py::arg("scene_files") = std::vector<std::string>{}, py::arg("model") = "",
        py::arg("camera") = "", py::arg("config_json") = "", py::arg("config_file") = "",
        py::arg("out") = "", py::arg("progress") = py::none(),
        "smart eval vergence: the closed loop's accuracy over scenes with ground truth");
  py::class_<PyMemory>(m, "Memory",
                       "The top-down memory of preferred and refused regions (fuzzy ART)")
      .def(py::init<const std::string&, const std::string&, const std::string&>(),
           py::arg("path") = "", py::arg("config_json") = "", py::arg("config_file") = "")
      .def("train_at", &PyMemory::trainAt, py::arg("image"), py::arg("x"), py::arg("y"),
           py::arg("decision"))
      .def("judge_at", &PyMemory::judgeAt, py::arg("image"), py::arg("x"), py::arg("y"))
      .def("save", &PyMemory::save, py::arg("path"))
      .def_property_readonly("preferred_categories", &PyMemory::preferredCategories)
      .def_property_readonly("refused_categories", &PyMemory::refusedCategories);

  m.def("eval_table1", &evalTable1, py::arg("images") = 300, py::arg("seed") = 1,
        py::arg("objects") = 8, py::arg("models") = std::vector<std::string>{},
        py::arg("busy_background") = true, py::arg("camera") = "", py::arg("calibration") = "",
        py::arg("config_json") = "", py::arg("config_file") = "", py::arg("out") = "",
        py::arg("progress") = py::none(), "smart eval table1: Table 1");
  m.def("eval_table2", &evalTable2, py::arg("train") = 96, py::arg("test") = 90,
        py::arg("seed") = 1, py::arg("objects") = 8, py::arg("train_regions") = 8,
        py::arg("preference_margin") = 0.0, py::arg("model") = "", py::arg("camera") = "",
        py::arg("calibration") = "", py::arg("config_json") = "", py::arg("config_file") = "",
        py::arg("out") = "", py::arg("progress") = py::none(), "smart eval table2: Table 2");
  m.def("eval_popout", &evalPopout, py::arg("scenes") = 20, py::arg("seed") = 1,
        py::arg("objects") = 8, py::arg("fixations") = 5, py::arg("model") = "",
        py::arg("camera") = "", py::arg("calibration") = "", py::arg("config_json") = "",
        py::arg("config_file") = "", py::arg("out") = "", py::arg("progress") = py::none(),
        "smart eval popout: Fig. 14");
  m.def("stereo_landmarks", &stereoLandmarks, py::arg("left"), py::arg("right"),
        py::arg("baseline") = 0.0, py::arg("hfov") = 50.0, py::arg("landmarks") = 5,
        py::arg("calibration") = "", py::arg("model") = "", py::arg("config_json") = "",
        py::arg("config_file") = "",
        "smart stereo: verified landmarks, disparity and depth of a fixed pair of photographs");
  m.def("saliency_map", &saliencyMap, py::arg("image"), py::arg("model") = "",
        py::arg("regions") = 5, py::arg("filters") = "", py::arg("config_json") = "",
        py::arg("config_file") = "", py::arg("memory") = nullptr,
        "The bottom-up saliency maps I, C, O, S, SM (float32, 1/4 of the image) and the scan path");
  m.def("read_image", &readImage, py::arg("path"),
        "An image file as (H, W, 3) uint8 BGR, top row first (SmartError naming a bad file)");
  m.def(
      "project_dir", [] { return smart::projectDataDir().string(); },
      "Where the project's models and scenes are: $SMART_HOME, else the source tree it was built "
      "from");
  m.attr("joint_names") =
      std::vector<std::string>{"neck_pan", "neck_tilt", "left_eye_pan", "right_eye_pan"};
}
