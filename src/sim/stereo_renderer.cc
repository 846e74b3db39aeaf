#include "sim/stereo_renderer.h"

#include <mujoco/mujoco.h>

#include "core/error.h"
#include "sim/gl_pixels.h"
#include "sim/mujoco_errors.h"

namespace smart {

struct StereoRenderer::Impl {
  mjvScene scene;
  mjrContext context;
  mjvOption option;
  mjvCamera camera;
  std::vector<unsigned char> rgb;
  std::vector<float> depth;
  std::vector<uint16_t> object_of_segid;  // scene geom index -> object id
  double znear = 0, zfar = 0;
};

StereoRenderer::StereoRenderer(const MujocoHead& head, int width, int height)
    : head_(head), width_(width), height_(height), impl_(std::make_unique<Impl>()) {
  installMujocoErrorHooks();
  const mjModel* m = head.model();
  require(width > 0 && height > 0, "image size must be positive, got " + std::to_string(width) +
                                       "x" + std::to_string(height));
  if (width > m->vis.global.offwidth || height > m->vis.global.offheight)
    throw SmartError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is above the offscreen buffer " + std::to_string(m->vis.global.offwidth) +
                     "x" + std::to_string(m->vis.global.offheight) + " of " +
                     head.sceneFile().string() + " (<visual><global offwidth offheight>)");
  Impl& p = *impl_;
  mjv_defaultScene(&p.scene);
  mjr_defaultContext(&p.context);
  mjv_defaultOption(&p.option);
  mjv_defaultCamera(&p.camera);
  mjv_makeScene(m, &p.scene, 4000);
  mjr_makeContext(m, &p.context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &p.context);
  if (p.context.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&p.context);
    mjv_freeScene(&p.scene);
    throw SmartError("MuJoCo: the offscreen framebuffer is not available in this GL context");
  }
  // Reflections cost a second pass on llvmpipe and add nothing the saliency model needs.
  p.scene.flags[mjRND_REFLECTION] = 0;
  p.camera.type = mjCAMERA_FIXED;
  p.rgb.resize(static_cast<size_t>(width) * height * 3);
  p.depth.resize(static_cast<size_t>(width) * height);
  p.znear = m->vis.map.znear * m->stat.extent;
  p.zfar = m->vis.map.zfar * m->stat.extent;
}

StereoRenderer::~StereoRenderer() {
  mjr_freeContext(&impl_->context);
  mjv_freeScene(&impl_->scene);
}

double StereoRenderer::metricDepth(float d) const {
  // OpenGL depth in MuJoCo 2.2 (0 near, 1 far; no reversed Z): invert the perspective mapping.
  const double n = impl_->znear, f = impl_->zfar;
  return n / (1.0 - d * (1.0 - n / f));
}

void StereoRenderer::render(StereoFrame& frame, unsigned channels) {
  renderEye(Eye::Left, frame.left, channels);
  renderEye(Eye::Right, frame.right, channels);
  frame.time = head_.time();
}

void StereoRenderer::renderEye(Eye eye, EyeImage& out, unsigned channels) {
  Impl& p = *impl_;
  const mjModel* m = head_.model();
  mjData* d = const_cast<mjData*>(head_.data());  // mjv_updateScene takes non-const data only
  p.camera.fixedcamid = head_.cameraId(eye);
  mjv_updateScene(m, d, &p.option, nullptr, &p.camera, mjCAT_ALL, &p.scene);
  const mjrRect viewport{0, 0, width_, height_};
  // Another renderer in this GL context (the viewer's scene camera) may have bound its own
  // offscreen framebuffer since: bind ours.
  mjr_setBuffer(mjFB_OFFSCREEN, &p.context);
  out.camera = head_.cameraIntrinsics(eye, width_, height_);
  out.world_T_camera = head_.cameraPose(eye);

  if (channels & (kRenderColor | kRenderDepth)) {
    mjr_render(viewport, &p.scene, &p.context);
    mjr_readPixels((channels & kRenderColor) ? p.rgb.data() : nullptr,
                   (channels & kRenderDepth) ? p.depth.data() : nullptr, viewport, &p.context);
    // GL rows are bottom-up, RGB: flip to top row first, BGR.
    if (channels & kRenderColor) glRgbToBgr(p.rgb.data(), width_, height_, out.color);
    if (channels & kRenderDepth) {
      out.depth.create(height_, width_, CV_32FC1);
      const float n = static_cast<float>(p.znear), k = static_cast<float>(1.0 - p.znear / p.zfar);
      for (int y = 0; y < height_; ++y) {
        const float* src = p.depth.data() + static_cast<size_t>(height_ - 1 - y) * width_;
        float* dst = out.depth.ptr<float>(y);
        for (int x = 0; x < width_; ++x) dst[x] = n / (1.0f - src[x] * k);
      }
    }
  }

  if (channels & kRenderSegmentation) {
    // Segment rendering colours each scene geom by its index + 1 (0 = nothing drawn).
    p.object_of_segid.assign(p.scene.ngeom, 0);
    for (int i = 0; i < p.scene.ngeom; ++i) {
      const mjvGeom& g = p.scene.geoms[i];
      if (g.objtype == mjOBJ_GEOM && g.objid >= 0) {
        const SceneObject* object = head_.objectOfBody(m->geom_bodyid[g.objid]);
        if (object) p.object_of_segid[i] = static_cast<uint16_t>(object->id);
      }
    }
    p.scene.flags[mjRND_SEGMENT] = 1;
    p.scene.flags[mjRND_IDCOLOR] = 1;
    mjr_render(viewport, &p.scene, &p.context);
    mjr_readPixels(p.rgb.data(), nullptr, viewport, &p.context);
    p.scene.flags[mjRND_SEGMENT] = 0;
    p.scene.flags[mjRND_IDCOLOR] = 0;
    out.segmentation.create(height_, width_, CV_16UC1);
    for (int y = 0; y < height_; ++y) {
      const unsigned char* src = p.rgb.data() + static_cast<size_t>(height_ - 1 - y) * width_ * 3;
      uint16_t* dst = out.segmentation.ptr<uint16_t>(y);
      for (int x = 0; x < width_; ++x) {
        const int segid = (src[3 * x] | (src[3 * x + 1] << 8) | (src[3 * x + 2] << 16)) - 1;
        dst[x] = (segid >= 0 && segid < p.scene.ngeom) ? p.object_of_segid[segid] : 0;
      }
    }
  }
}

}  // namespace smart
