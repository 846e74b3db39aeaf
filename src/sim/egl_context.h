// EglContext: a desktop-OpenGL context with no window and no display server, for MuJoCo's
// offscreen renderer. Tries Mesa's surfaceless platform, then the EGL device platform, then
// the default display; throws SmartError naming each attempt when none works.
#pragma once

#include <string>

namespace smart {

class EglContext {
 public:
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Makes the context current on the calling thread (it is current after construction).
  void makeCurrent();
  // Leaves the calling thread with no EGL context, so that another window API (a GLX window's
  // context) can be made current: libglvnd refuses a second API's context while one is current.
  void release();
  // "surfaceless", "device" or "default": the platform that worked.
  const std::string& platform() const { return platform_; }

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string platform_;
};

// The process's one context, made on first use and current on the calling thread. It is never
// destroyed: eglTerminate at exit would unload Mesa's driver before LeakSanitizer's exit scan,
// which then cannot attribute (or suppress) the driver's own allocations.
EglContext& sharedEglContext();

}  // namespace smart
