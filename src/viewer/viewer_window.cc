#include "viewer/viewer_window.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "sim/gl_pixels.h"

namespace smart {
namespace {

std::string& lastGlfwError() {
  static std::string message;
  return message;
}

void recordGlfwError(int code, const char* description) {
  lastGlfwError() = description ? description : "GLFW error " + std::to_string(code);
}

ViewerWindow& owner(GLFWwindow* w) {
  return *static_cast<ViewerWindow*>(glfwGetWindowUserPointer(w));
}

}  // namespace

ViewerWindow::ViewerWindow(const std::string& title, cv::Size picture_size)
    : picture_size_(picture_size) {
  glfwSetErrorCallback(recordGlfwError);
  if (!glfwInit()) throw SmartError("cannot open a window: " + lastGlfwError());
  // A compatibility context of any version: the picture is one textured quad.
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  window_ =
      glfwCreateWindow(picture_size.width, picture_size.height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string reason = lastGlfwError();
    glfwTerminate();
    throw SmartError("cannot open a window: " + reason);
  }
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, onKey);
  glfwSetMouseButtonCallback(window_, onButton);
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetScrollCallback(window_, onScroll);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // the control loop sets the pace, not the display's refresh
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glfwMakeContextCurrent(nullptr);
}

ViewerWindow::~ViewerWindow() {
  glfwMakeContextCurrent(window_);
  glDeleteTextures(1, &texture_);
  glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void ViewerWindow::poll(double timeout_s) {
  if (timeout_s > 0)
    glfwWaitEventsTimeout(timeout_s);
  else
    glfwPollEvents();
}

bool ViewerWindow::closeRequested() const { return glfwWindowShouldClose(window_); }

std::vector<ViewerAction> ViewerWindow::takeActions() { return std::exchange(actions_, {}); }

CameraMotion ViewerWindow::takeCameraMotion() { return std::exchange(motion_, {}); }

void ViewerWindow::onKey(GLFWwindow* w, int key, int, int action, int) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  ViewerWindow& self = owner(w);
  switch (key) {
    case GLFW_KEY_SPACE:
      self.actions_.push_back(ViewerAction::TogglePause);
      break;
    case GLFW_KEY_N:
    case GLFW_KEY_RIGHT:
      self.actions_.push_back(ViewerAction::Step);
      break;
    case GLFW_KEY_R:
      self.actions_.push_back(ViewerAction::Reset);
      break;
    case GLFW_KEY_O:
      self.actions_.push_back(ViewerAction::ToggleOverlays);
      break;
    case GLFW_KEY_S:
      self.actions_.push_back(ViewerAction::Screenshot);
      break;
    case GLFW_KEY_P:
      self.actions_.push_back(ViewerAction::Prefer);
      break;
    case GLFW_KEY_X:
      self.actions_.push_back(ViewerAction::Refuse);
      break;
    case GLFW_KEY_C:
      self.actions_.push_back(ViewerAction::ResetCamera);
      break;
    case GLFW_KEY_Q:
    case GLFW_KEY_ESCAPE:
      self.actions_.push_back(ViewerAction::Quit);
      break;
    default:
      break;
  }
}

cv::Point2d ViewerWindow::toPicture(double x, double y) const {
  if (drawn_.width <= 0 || drawn_.height <= 0) return {x, y};
  // Window coordinates to picture pixels (the window may be scaled or letterboxed).
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fw, &fh);
  const double sx = ww > 0 ? static_cast<double>(fw) / ww : 1,
               sy = wh > 0 ? static_cast<double>(fh) / wh : 1;
  return {(x * sx - drawn_.x) * picture_size_.width / drawn_.width,
          (y * sy - drawn_.y) * picture_size_.height / drawn_.height};
}

void ViewerWindow::onButton(GLFWwindow* w, int button, int action, int) {
  ViewerWindow& self = owner(w);
  if (action == GLFW_RELEASE) {
    if (button == self.dragging_) self.dragging_ = -1;
    return;
  }
  // The pointer where the events put it, not where it is now (glfwGetCursorPos asks the
  // server): a press and the moves after it often arrive in one poll.
  if (self.scene_rect_.contains(cv::Point(self.toPicture(self.last_x_, self.last_y_))))
    self.dragging_ = button;
}

void ViewerWindow::onCursor(GLFWwindow* w, double x, double y) {
  ViewerWindow& self = owner(w);
  const cv::Point2d a = self.toPicture(self.last_x_, self.last_y_), b = self.toPicture(x, y);
  self.last_x_ = x;
  self.last_y_ = y;
  if (self.dragging_ < 0) return;
  const double h = std::max(1, self.scene_rect_.height);
  const double dx = (b.x - a.x) / h, dy = (b.y - a.y) / h;
  if (self.dragging_ == GLFW_MOUSE_BUTTON_LEFT) {
    self.motion_.orbit_dx += dx;
    self.motion_.orbit_dy += dy;
  } else {
    self.motion_.pan_dx += dx;
    self.motion_.pan_dy += dy;
  }
}

void ViewerWindow::onScroll(GLFWwindow* w, double, double dy) {
  ViewerWindow& self = owner(w);
  if (self.scene_rect_.contains(cv::Point(self.toPicture(self.last_x_, self.last_y_))))
    self.motion_.zoom -= 0.05 * dy;
}

void ViewerWindow::show(const cv::Mat& picture, cv::Mat* screenshot) {
  require(picture.type() == CV_8UC3 && picture.isContinuous(),
          "viewer: picture must be continuous BGR");
  picture_size_ = picture.size();
  glfwMakeContextCurrent(window_);
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  // Largest rectangle of the picture's aspect that fits, centred.
  const double scale =
      std::min(static_cast<double>(fw) / picture.cols, static_cast<double>(fh) / picture.rows);
  const int dw = std::max(1, static_cast<int>(picture.cols * scale));
  const int dh = std::max(1, static_cast<int>(picture.rows * scale));
  drawn_ = cv::Rect((fw - dw) / 2, (fh - dh) / 2, dw, dh);
  glViewport(0, 0, fw, fh);
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, fw, fh, 0, -1, 1);  // window pixels, y down: the picture's top row at the top
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, picture.cols, picture.rows, 0, GL_BGR, GL_UNSIGNED_BYTE,
               picture.data);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2i(drawn_.x, drawn_.y);
  glTexCoord2f(1, 0);
  glVertex2i(drawn_.x + dw, drawn_.y);
  glTexCoord2f(1, 1);
  glVertex2i(drawn_.x + dw, drawn_.y + dh);
  glTexCoord2f(0, 1);
  glVertex2i(drawn_.x, drawn_.y + dh);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  if (screenshot) {
    // The back buffer as drawn, before the swap; GL rows are bottom-up.
    glFinish();
    pixels_.resize(static_cast<size_t>(dw) * dh * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(drawn_.x, fh - drawn_.y - dh, dw, dh, GL_RGB, GL_UNSIGNED_BYTE, pixels_.data());
    glRgbToBgr(pixels_.data(), dw, dh, *screenshot);
  }
  glfwSwapBuffers(window_);
  glfwMakeContextCurrent(nullptr);
}

}  // namespace smart
