#include "sim/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <vector>

#include "core/error.h"

namespace smart {
namespace {

std::string eglErrorName(EGLint code) {
  switch (code) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(code);
  }
}

// Candidate displays in order of preference: surfaceless (Mesa, no GPU), device (GPU drivers),
// default (a display server, if any).
struct Candidate {
  std::string name;
  EGLDisplay display;
};

std::vector<Candidate> candidateDisplays() {
  std::vector<Candidate> out;
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (getPlatformDisplay) {
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) out.push_back({"surfaceless", d});
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (queryDevices) {
      EGLDeviceEXT devices[8];
      EGLint count = 0;
      if (queryDevices(8, devices, &count)) {
        for (EGLint i = 0; i < count; ++i) {
          EGLDisplay dd = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          if (dd != EGL_NO_DISPLAY) out.push_back({"device" + std::to_string(i), dd});
        }
      }
    }
  }
  EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (d != EGL_NO_DISPLAY) out.push_back({"default", d});
  return out;
}

}  // namespace

EglContext::EglContext() {
  std::string attempts;
  for (const Candidate& c : candidateDisplays()) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(c.display, &major, &minor)) {
      attempts += " " + c.name + ": eglInitialize " + eglErrorName(eglGetError()) + ";";
      continue;
    }
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,
                                     EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_DEPTH_SIZE,
                                     24,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_NONE};
    EGLConfig config = nullptr;
    EGLint num_configs = 0;
    if (!eglChooseConfig(c.display, config_attribs, &config, 1, &num_configs) || num_configs < 1) {
      // Surfaceless contexts need no config surface type; retry without it.
      const EGLint any_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      if (!eglChooseConfig(c.display, any_attribs, &config, 1, &num_configs) || num_configs < 1) {
        attempts += " " + c.name + ": no OpenGL config;";
        eglTerminate(c.display);
        continue;
      }
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      attempts += " " + c.name + ": eglBindAPI(OpenGL) " + eglErrorName(eglGetError()) + ";";
      eglTerminate(c.display);
      continue;
    }
    // MuJoCo 2.2 uses fixed-function calls: it needs a compatibility-profile context.
    const EGLint context_attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
    EGLContext ctx = eglCreateContext(c.display, config, EGL_NO_CONTEXT, context_attribs);
    if (ctx == EGL_NO_CONTEXT) {
      attempts += " " + c.name + ": eglCreateContext " + eglErrorName(eglGetError()) + ";";
      eglTerminate(c.display);
      continue;
    }
    if (!eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
      attempts += " " + c.name + ": eglMakeCurrent " + eglErrorName(eglGetError()) + ";";
      eglDestroyContext(c.display, ctx);
      eglTerminate(c.display);
      continue;
    }
    display_ = c.display;
    context_ = ctx;
    platform_ = c.name;
    return;
  }
  if (attempts.empty()) attempts = " no EGL display found;";
  attempts.pop_back();
  throw SmartError("no EGL: cannot create a headless OpenGL context (tried" + attempts + ")");
}

EglContext::~EglContext() {
  if (display_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
}

void EglContext::makeCurrent() {
  require(eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE,
          "EGL: cannot make the context current: " + eglErrorName(eglGetError()));
}

void EglContext::release() {
  require(eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT) == EGL_TRUE,
          "EGL: cannot release the context: " + eglErrorName(eglGetError()));
}

EglContext& sharedEglContext() {
  static EglContext* context = new EglContext();
  context->makeCurrent();
  return *context;
}

}  // namespace smart
