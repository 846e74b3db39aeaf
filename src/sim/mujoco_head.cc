#include "sim/mujoco_head.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdlib>

#include "core/error.h"
#include "core/file_read.h"
#include "sim/mujoco_errors.h"
#include "sim/scene_values.h"

namespace smart {
namespace {

constexpr const char* kHeadHint = " (a scene must include models/smart_head.xml)";
// Eye separation accepted from a scene and from setBaseline (--baseline).
constexpr double kMinBaseline = 0.02, kMaxBaseline = 0.5;

int requireId(const mjModel* m, mjtObj type, std::string_view name, const char* what,
              const std::filesystem::path& file) {
  const int id = mj_name2id(m, type, std::string(name).c_str());
  if (id < 0)
    throw SmartError(file.string() + ": no SMART head: " + what + " '" + std::string(name) +
                     "' missing" + kHeadHint);
  return id;
}

// The data of custom numeric field `name`, which must hold `size` numbers.
const mjtNum* requireNumeric(const mjModel* m, const char* name, int size,
                             const std::filesystem::path& file) {
  const int id = requireId(m, mjOBJ_NUMERIC, name, "custom numeric", file);
  if (m->numeric_size[id] != size)
    throw SmartError(file.string() + ": custom numeric '" + name + "' must hold " +
                     std::to_string(size) + " numbers, has " + std::to_string(m->numeric_size[id]));
  return m->numeric_data + m->numeric_adr[id];
}

// A float of mjVisual as the scene wrote it (its shortest decimal), not its binary expansion, so
// that an error quotes 0.002 and not 0.0020000000949949026.
double asWritten(float f) { return std::strtod(fmt::format("{}", f).c_str(), nullptr); }

}  // namespace

void MujocoHead::ModelDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void MujocoHead::DataDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

MujocoHead::MujocoHead(const std::filesystem::path& scene_file) : scene_file_(scene_file) {
  installMujocoErrorHooks();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(scene_file, ec))
    throw SmartError(scene_file.string() + ": scene file not found");
  char error[1024] = "";
  model_.reset(mj_loadXML(scene_file.c_str(), nullptr, error, sizeof(error)));
  if (!model_) {
    std::string message = error;
    for (char& c : message)
      if (c == '\n') c = ' ';
    while (!message.empty() && message.back() == ' ') message.pop_back();
    throw SmartError(scene_file.string() + ": cannot load MJCF: " + message);
  }
  takeMujocoWarnings();  // compile-time notes are not the caller's business
  requireFiniteScene(model_.get(), scene_file);
  data_.reset(mj_makeData(model_.get()));
  require(data_ != nullptr, scene_file.string() + ": MuJoCo cannot allocate mjData");
  validateHead();
  collectObjects();
  motion_ = SceneMotion(model_.get(), scene_file_);
  motion_.apply(data_.get(), data_->time);
  mj_forward(model_.get(), data_.get());
}

MujocoHead::~MujocoHead() = default;

// The values of the scene the project interprets itself, each checked in range with the file and
// field named (every number is already known to be finite, requireFiniteScene).
void MujocoHead::validateHead() {
  const mjModel* m = model_.get();
  const std::string file = scene_file_.string();
  for (int i = 0; i < kHeadJointCount; ++i) {
    const std::string name(kHeadJointNames[i]);
    const int j = requireId(m, mjOBJ_JOINT, name, "joint", scene_file_);
    if (m->jnt_type[j] != mjJNT_HINGE)
      throw SmartError(file + ": joint '" + name + "' must be a hinge");
    qpos_adr_[i] = m->jnt_qposadr[j];
    dof_adr_[i] = m->jnt_dofadr[j];
    actuator_ids_[i] = requireId(m, mjOBJ_ACTUATOR, name, "actuator", scene_file_);
    if (m->actuator_trnid[2 * actuator_ids_[i]] != j)
      throw SmartError(file + ": actuator '" + name + "' does not drive joint '" + name + "'");
    if (m->jnt_limited[j]) {
      // The head rests at 0 (the encoders' zero) and an eye or the neck turns less than a half
      // turn.
      limits_.lower[i] = requireFiniteIn(m->jnt_range[2 * j], -M_PI, 0, file,
                                         "joint '" + name + "' range[0] (rad)");
      limits_.upper[i] = requireFiniteIn(m->jnt_range[2 * j + 1], 0, M_PI, file,
                                         "joint '" + name + "' range[1] (rad)");
    } else {
      limits_.lower[i] = -M_PI;
      limits_.upper[i] = M_PI;
    }
    // A servo that clips its target short of the joint range would stop where the loop never
    // commanded it.
    const int a = actuator_ids_[i];
    if (m->actuator_ctrllimited[a] && (m->actuator_ctrlrange[2 * a] > limits_.lower[i] ||
                                       m->actuator_ctrlrange[2 * a + 1] < limits_.upper[i]))
      throw SmartError(
          fmt::format("{}: actuator '{}' ctrlrange [{}, {}] must cover its joint's range [{}, {}]",
                      file, name, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1],
                      limits_.lower[i], limits_.upper[i]));
  }
  for (int e = 0; e < 2; ++e) {
    const std::string name(kEyeCameraNames[e]);
    camera_ids_[e] = requireId(m, mjOBJ_CAMERA, name, "camera", scene_file_);
    requireFiniteIn(m->cam_fovy[camera_ids_[e]], 1, 170, file, "camera '" + name + "' fovy (deg)");
    const mjtNum* q = m->cam_quat + 4 * camera_ids_[e];
    model_camera_quat_[e] = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    eye_body_ids_[e] = requireId(m, mjOBJ_BODY, name, "body", scene_file_);
  }
  head_body_id_ = requireId(m, mjOBJ_BODY, "head_base", "body", scene_file_);
  tilt_body_id_ = requireId(m, mjOBJ_BODY, "neck_tilt_link", "body", scene_file_);
  // Eyes on the head's left (+y) and right, no farther apart than --baseline accepts.
  const mjtNum* l = m->body_pos + 3 * eye_body_ids_[0];
  const mjtNum* r = m->body_pos + 3 * eye_body_ids_[1];
  requireFiniteIn(l[1] - r[1], kMinBaseline, kMaxBaseline, file,
                  "baseline (left_eye pos[1] - right_eye pos[1], m)");
  const int tilt = requireId(m, mjOBJ_SENSOR, "tilt_sensor", "sensor", scene_file_);
  if (m->sensor_type[tilt] != mjSENS_ACCELEROMETER)
    throw SmartError(file + ": sensor 'tilt_sensor' must be an accelerometer");
  tilt_sensor_adr_ = m->sensor_adr[tilt];
  // Counts travel as int32 at up to half a turn either side of a zero offset.
  encoder_counts_per_rev_ =
      requireFiniteIn(*requireNumeric(m, "smart_encoder_counts_per_rev", 1, scene_file_), 100, 1e8,
                      file, "custom numeric 'smart_encoder_counts_per_rev'");
  if (encoder_counts_per_rev_ != std::round(encoder_counts_per_rev_))
    throw SmartError(
        fmt::format("{}: custom numeric 'smart_encoder_counts_per_rev' is {}, expected "
                    "a whole number of counts",
                    file, encoder_counts_per_rev_));
  const mjtNum* v = requireNumeric(m, "smart_velocity_limit", kHeadJointCount, scene_file_);
  for (int i = 0; i < kHeadJointCount; ++i)
    limits_.velocity[i] =
        requireFiniteIn(v[i], 1e-3, 50, file,
                        fmt::format("custom numeric 'smart_velocity_limit'[{}] ({}, rad/s)", i,
                                    kHeadJointNames[i]));
  // A control frame (20 ms) needs physics steps of its own; MuJoCo accepts 0 and negatives.
  requireFiniteIn(m->opt.timestep, 1e-5, 0.01, file, "option timestep (s)");
  // The renderer's clipping planes: the nearest object (0.3 m) must be in front of the near one.
  const double znear = asWritten(m->vis.map.znear) * m->stat.extent;
  const double zfar = asWritten(m->vis.map.zfar) * m->stat.extent;
  requireFiniteIn(znear, 1e-4, 0.25, file, "visual map znear * statistic extent (near plane, m)");
  requireFiniteIn(zfar, 2 * znear, 1e6, file, "visual map zfar * statistic extent (far plane, m)");
}

void MujocoHead::collectObjects() {
  const mjModel* m = model_.get();
  object_index_of_body_.assign(m->nbody, -1);
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_parentid[b] != 0 || b == head_body_id_) continue;
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (!name || !*name) continue;
    SceneObject object{b, name, ""};
    const std::string custom = "class:" + object.name;
    const int text = mj_name2id(m, mjOBJ_TEXT, custom.c_str());
    if (text >= 0) {
      object.object_class = std::string(m->text_data + m->text_adr[text]);
    } else {
      object.object_class = object.name.substr(0, object.name.find('_'));
    }
    object_index_of_body_[b] = static_cast<int>(objects_.size());
    objects_.push_back(std::move(object));
  }
}

const SceneObject* MujocoHead::objectOfBody(int body_id) const {
  if (body_id <= 0 || body_id >= model_->nbody) return nullptr;
  const int index = object_index_of_body_[model_->body_rootid[body_id]];
  return index < 0 ? nullptr : &objects_[index];
}

void MujocoHead::step(int steps, const std::function<void(int)>& before_step) {
  for (int i = 0; i < steps; ++i) {
    if (before_step) before_step(i);
    motion_.apply(data_.get(), data_->time);
    mj_step(model_.get(), data_.get());
  }
  motion_.apply(data_.get(), data_->time);
  mj_forward(model_.get(), data_.get());
}

double MujocoHead::time() const { return data_->time; }
double MujocoHead::timestep() const { return model_->opt.timestep; }

void MujocoHead::reset() {
  mj_resetData(model_.get(), data_.get());
  motion_.apply(data_.get(), data_->time);
  mj_forward(model_.get(), data_.get());
}

void MujocoHead::setSceneTime(double t) {
  data_->time = t;
  motion_.apply(data_.get(), data_->time);
  mj_forward(model_.get(), data_.get());
}

Eigen::Vector3d MujocoHead::bodyPosition(int body_id) const {
  require(body_id >= 0 && body_id < model_->nbody,
          "bodyPosition: no body " + std::to_string(body_id));
  const mjtNum* p = data_->xpos + 3 * body_id;
  return {p[0], p[1], p[2]};
}

JointVector MujocoHead::jointAngles() const {
  JointVector q;
  for (int i = 0; i < kHeadJointCount; ++i) q[i] = data_->qpos[qpos_adr_[i]];
  return q;
}

JointVector MujocoHead::jointVelocities() const {
  JointVector v;
  for (int i = 0; i < kHeadJointCount; ++i) v[i] = data_->qvel[dof_adr_[i]];
  return v;
}

JointVector MujocoHead::jointTargets() const {
  JointVector t;
  for (int i = 0; i < kHeadJointCount; ++i) t[i] = data_->ctrl[actuator_ids_[i]];
  return t;
}

void MujocoHead::setJointTargets(const JointVector& targets) {
  limits_.requireWithin(targets);
  for (int i = 0; i < kHeadJointCount; ++i) data_->ctrl[actuator_ids_[i]] = targets[i];
}

void MujocoHead::setPose(const JointVector& q) {
  setJointTargets(q);
  for (int i = 0; i < kHeadJointCount; ++i) {
    data_->qpos[qpos_adr_[i]] = q[i];
    data_->qvel[dof_adr_[i]] = 0;
  }
  mj_forward(model_.get(), data_.get());
}

Eigen::Vector3d MujocoHead::tiltAcceleration() const {
  const mjtNum* a = data_->sensordata + tilt_sensor_adr_;
  return {a[0], a[1], a[2]};
}

Eigen::Isometry3d MujocoHead::cameraPose(Eye eye) const {
  const int id = cameraId(eye);
  Eigen::Matrix3d r_world_mj;  // columns: MuJoCo camera axes (+x right, +y up, looks along -z)
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col)
      r_world_mj(row, col) = data_->cam_xmat[9 * id + 3 * row + col];
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r_world_mj * Eigen::Vector3d(1, -1, -1).asDiagonal();
  pose.translation() = Eigen::Vector3d(data_->cam_xpos[3 * id], data_->cam_xpos[3 * id + 1],
                                       data_->cam_xpos[3 * id + 2]);
  return pose;
}

void MujocoHead::setCameraMounting(Eye eye, double zero_offset_rad, double pitch_offset_rad) {
  require(std::isfinite(zero_offset_rad) && std::isfinite(pitch_offset_rad),
          "camera mounting offsets must be finite");
  const int id = cameraId(eye);
  // Eye body frame: +x forward, +y left, +z up (the pan axis). A camera pitched down turns about
  // the body's +y axis; the zero offset turns it about +z, after the pitch, as the shaft would.
  const Eigen::Quaterniond q = Eigen::AngleAxisd(zero_offset_rad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch_offset_rad, Eigen::Vector3d::UnitY()) *
                               model_camera_quat_[static_cast<int>(eye)];
  mjtNum* dst = model_->cam_quat + 4 * id;
  dst[0] = q.w();
  dst[1] = q.x();
  dst[2] = q.y();
  dst[3] = q.z();
  mj_forward(model_.get(), data_.get());
}

void MujocoHead::setCameraFovy(Eye eye, double fovy_rad) {
  require(std::isfinite(fovy_rad) && fovy_rad > 0 && fovy_rad < M_PI,
          "camera field of view must be in (0, 180) degrees");
  model_->cam_fovy[cameraId(eye)] = fovy_rad * 180.0 / M_PI;
}

void MujocoHead::setOffscreenSamples(int samples) {
  require(samples >= 0 && samples <= 16, "offscreen samples must be in [0, 16]");
  model_->vis.quality.offsamples = samples;
}

PinholeCamera MujocoHead::cameraIntrinsics(Eye eye, int width, int height) const {
  const double fovy_deg = model_->cam_fovy[cameraId(eye)];
  return PinholeCamera::fromVerticalFov(fovy_deg * M_PI / 180.0, width, height);
}

HeadGeometry MujocoHead::geometry() const {
  auto vec = [&](int body) {
    const mjtNum* p = model_->body_pos + 3 * body;
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  HeadGeometry g;
  g.tilt_offset = vec(tilt_body_id_);
  g.left_eye_offset = vec(eye_body_ids_[0]);
  g.right_eye_offset = vec(eye_body_ids_[1]);
  return g;
}

Eigen::Isometry3d MujocoHead::worldTbase() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const mjtNum* p = data_->xpos + 3 * head_body_id_;
  const mjtNum* r = data_->xmat + 9 * head_body_id_;
  for (int i = 0; i < 3; ++i) {
    t.translation()[i] = p[i];
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = r[3 * i + j];
  }
  return t;
}

double MujocoHead::baseline() const {
  const mjtNum* l = model_->body_pos + 3 * eye_body_ids_[0];
  const mjtNum* r = model_->body_pos + 3 * eye_body_ids_[1];
  return std::abs(l[1] - r[1]);
}

void MujocoHead::setBaseline(double metres) {
  require(std::isfinite(metres) && metres >= kMinBaseline && metres <= kMaxBaseline,
          fmt::format("baseline {} m is outside [{}, {}] m", metres, kMinBaseline, kMaxBaseline));
  model_->body_pos[3 * eye_body_ids_[0] + 1] = 0.5 * metres;
  model_->body_pos[3 * eye_body_ids_[1] + 1] = -0.5 * metres;
  mj_forward(model_.get(), data_.get());
}

}  // namespace smart
