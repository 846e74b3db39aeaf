#include "viewer/scene_camera.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "sim/gl_pixels.h"
#include "sim/mujoco_errors.h"

namespace smart {

struct SceneCamera::Impl {
  mjvScene scene;
  mjrContext context;
  mjvOption option;
  mjvCamera camera;
  std::vector<unsigned char> rgb;
  cv::Mat rendered;  // at the render size, when it differs from the view's
};

SceneCamera::SceneCamera(const MujocoHead& head, int width, int height)
    : head_(head), width_(width), height_(height), impl_(std::make_unique<Impl>()) {
  installMujocoErrorHooks();
  const mjModel* m = head.model();
  require(width > 0 && height > 0, "scene view size must be positive, got " +
                                       std::to_string(width) + "x" + std::to_string(height));
  const double fit = std::min({1.0, static_cast<double>(m->vis.global.offwidth) / width,
                               static_cast<double>(m->vis.global.offheight) / height});
  render_width_ = static_cast<int>(width * fit);
  render_height_ = static_cast<int>(height * fit);
  Impl& p = *impl_;
  mjv_defaultScene(&p.scene);
  mjr_defaultContext(&p.context);
  mjv_defaultOption(&p.option);
  mjv_makeScene(m, &p.scene, 4000);
  mjr_makeContext(m, &p.context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &p.context);
  p.scene.flags[mjRND_REFLECTION] = 0;
  p.rgb.resize(static_cast<size_t>(render_width_) * render_height_ * 3);
  resetView();
}

SceneCamera::~SceneCamera() {
  mjr_freeContext(&impl_->context);
  mjv_freeScene(&impl_->scene);
}

void SceneCamera::resetView() {
  // Behind the head, a little to its left and above, looking past it into the scene.
  mjvCamera& c = impl_->camera;
  mjv_defaultFreeCamera(head_.model(), &c);
  const Eigen::Isometry3d l = head_.cameraPose(Eye::Left), r = head_.cameraPose(Eye::Right);
  const Eigen::Vector3d centre = 0.5 * (l.translation() + r.translation());
  const Eigen::Vector3d forward = l.linear().col(2);  // optical axis (+z of the OpenCV frame)
  const Eigen::Vector3d lookat = centre + 0.6 * forward;
  for (int i = 0; i < 3; ++i) c.lookat[i] = lookat[i];
  c.distance = 1.5;
  c.azimuth = std::atan2(forward.y(), forward.x()) * 180.0 / M_PI + 35.0;
  c.elevation = -28.0;
}

void SceneCamera::orbit(double dx, double dy) {
  mjv_moveCamera(head_.model(), mjMOUSE_ROTATE_V, dx, dy, &impl_->scene, &impl_->camera);
}
void SceneCamera::pan(double dx, double dy) {
  mjv_moveCamera(head_.model(), mjMOUSE_MOVE_V, dx, dy, &impl_->scene, &impl_->camera);
}
void SceneCamera::zoom(double amount) {
  mjv_moveCamera(head_.model(), mjMOUSE_ZOOM, 0, amount, &impl_->scene, &impl_->camera);
}

namespace {

mjvGeom* addGeom(mjvScene& scene) {
  if (scene.ngeom >= scene.maxgeom) return nullptr;
  return &scene.geoms[scene.ngeom++];
}

void addSphere(mjvScene& scene, const Eigen::Vector3d& at, double radius, const float rgba[4]) {
  mjvGeom* g = addGeom(scene);
  if (!g) return;
  const mjtNum size[3] = {radius, radius, radius}, pos[3] = {at.x(), at.y(), at.z()};
  mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, rgba);
  g->category = mjCAT_DECOR;
}

void addLine(mjvScene& scene, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
             const float rgba[4]) {
  mjvGeom* g = addGeom(scene);
  if (!g) return;
  mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
  mjv_makeConnector(g, mjGEOM_CAPSULE, 0.002, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  g->category = mjCAT_DECOR;
}

}  // namespace

void SceneCamera::render(const GazeMarks& marks, cv::Mat& out) {
  Impl& p = *impl_;
  const mjModel* m = head_.model();
  mjData* d = const_cast<mjData*>(head_.data());  // mjv_updateScene takes non-const data only
  mjv_updateScene(m, d, &p.option, nullptr, &p.camera, mjCAT_ALL, &p.scene);
  static constexpr float kFixated[4] = {0.2f, 1.0f, 0.3f, 1.0f};
  static constexpr float kEstimate[4] = {1.0f, 0.85f, 0.0f, 1.0f};
  static constexpr float kSight[2][4] = {{1.0f, 0.85f, 0.0f, 0.8f}, {0.0f, 0.9f, 1.0f, 0.8f}};
  // A fixated place is usually inside its object: a pin stands up from it so it shows.
  for (const Eigen::Vector3d& f : marks.fixated) {
    const Eigen::Vector3d head = f + Eigen::Vector3d(0, 0, 0.12);
    addLine(p.scene, f, head, kFixated);
    addSphere(p.scene, head, 0.012, kFixated);
  }
  if (marks.have_estimate) {
    addSphere(p.scene, marks.estimate, 0.015, kEstimate);
    for (int e = 0; e < 2; ++e) addLine(p.scene, marks.eyes[e], marks.estimate, kSight[e]);
  }
  const mjrRect viewport{0, 0, render_width_, render_height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &p.context);  // the eyes' renderer binds its own between frames
  mjr_render(viewport, &p.scene, &p.context);
  mjr_readPixels(p.rgb.data(), nullptr, viewport, &p.context);
  if (render_width_ == width_ && render_height_ == height_) {
    glRgbToBgr(p.rgb.data(), width_, height_, out);
    return;
  }
  glRgbToBgr(p.rgb.data(), render_width_, render_height_, p.rendered);
  cv::resize(p.rendered, out, cv::Size(width_, height_), 0, 0, cv::INTER_LINEAR);
}

}  // namespace smart
