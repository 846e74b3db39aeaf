// ViewerWindow: a GLFW window on the X display that shows a BGR picture (uploaded as a texture,
// scaled to the window with its aspect kept) and turns keys and mouse into viewer actions and
// free-camera motion. Its OpenGL context (GLX) is current only while it draws.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

struct GLFWwindow;

namespace smart {

enum class ViewerAction {
  TogglePause,
  Step,
  Reset,
  ToggleOverlays,
  Screenshot,
  Prefer,
  Refuse,
  ResetCamera,
  Quit,
  Answer,  // scripts only: an answer to the head's question, as if typed at the terminal
};

// Mouse motion over the scene panel since the last take, as fractions of the panel's height.
struct CameraMotion {
  double orbit_dx = 0, orbit_dy = 0, pan_dx = 0, pan_dy = 0, zoom = 0;
  bool any() const { return orbit_dx || orbit_dy || pan_dx || pan_dy || zoom; }
};

class ViewerWindow {
 public:
  // Opens a window of the picture's size. Throws SmartError with GLFW's reason when no window
  // can be opened (no X server, no GLX).
  ViewerWindow(const std::string& title, cv::Size picture_size);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;

  // Handles pending window events; waits up to timeout_s for one when timeout_s > 0.
  void poll(double timeout_s = 0);
  bool closeRequested() const;
  std::vector<ViewerAction> takeActions();
  CameraMotion takeCameraMotion();
  // The picture rectangle where mouse motion moves the free camera (picture pixels).
  void setSceneRect(const cv::Rect& rect) { scene_rect_ = rect; }

  // Draws picture (CV_8UC3 BGR) and shows it. With screenshot, also reads back what was drawn
  // (the window's pixels inside the picture, BGR, top row first).
  void show(const cv::Mat& picture, cv::Mat* screenshot = nullptr);

 private:
  static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void onButton(GLFWwindow* w, int button, int action, int mods);
  static void onCursor(GLFWwindow* w, double x, double y);
  static void onScroll(GLFWwindow* w, double dx, double dy);
  cv::Point2d toPicture(double window_x, double window_y) const;

  GLFWwindow* window_ = nullptr;
  unsigned texture_ = 0;
  cv::Size picture_size_;
  cv::Rect drawn_;  // where the picture is in the window (window pixels)
  cv::Rect scene_rect_;
  std::vector<ViewerAction> actions_;
  CameraMotion motion_;
  int dragging_ = -1;               // GLFW mouse button held since a press inside the scene panel
  double last_x_ = 0, last_y_ = 0;  // the pointer as the last cursor event had it (window)
  std::vector<unsigned char> pixels_;
};

}  // namespace smart
