// FrameRecorder: a VergenceObserver that writes every control frame for people, as the viewer
// shows it (HeadView: both eyes with the landmark, both SMs with the scan path, the scene from a
// free camera, depth and status): frame_NNNNN.png and one MJPG video, vergence.avi.
#pragma once

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "controllers/vergence_controller.h"
#include "viewer/head_view.h"
#include "viewer/scene_camera.h"

namespace smart {

class FrameRecorder : public VergenceObserver {
 public:
  // fps: the video's frame rate (the control rate gives real-time playback). scene: the
  // simulated world for the scene panel (not owned; null: no scene panel, e.g. a real head);
  // rendering it needs the current EGL context.
  FrameRecorder(const std::filesystem::path& dir, double fps, const MujocoHead* scene = nullptr,
                bool write_pngs = true);
  ~FrameRecorder() override;

  void onFrame(const FrameView& view) override;
  void onFixation(const FixationEvent& f) override { view_.onFixation(f); }
  void onRejection(const RejectionEvent& r) override { view_.onRejection(r); }
  int framesWritten() const { return written_; }

 private:
  std::filesystem::path dir_;
  double fps_;
  bool write_pngs_;
  const MujocoHead* scene_;
  HeadView view_;
  std::unique_ptr<SceneCamera> camera_;
  cv::Mat scene_image_, canvas_;
  cv::VideoWriter video_;
  int written_ = 0;
};

}  // namespace smart
