// FrameRecorder: a VergenceObserver that draws every control frame for people: both eyes side by
// side with the saliency map blended in, the scan path (search frames), the landmark cross-hair
// and depth (tracking frames); written as frame_NNNNN.png and as one MJPG video, vergence.avi.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "controllers/vergence_controller.h"

namespace smart {

class FrameRecorder : public VergenceObserver {
 public:
  // fps: the video's frame rate (the control rate gives real-time playback).
  FrameRecorder(const std::filesystem::path& dir, double fps, bool write_pngs = true);
  ~FrameRecorder() override;

  void onFrame(const FrameView& view) override;
  void onFixation(const FixationEvent& f) override {
    last_fixation_ = f;
    have_fixation_ = true;
  }

  // The picture of one frame (also what the viewer shows).
  static void compose(const FrameView& view, const FixationEvent* last_fixation, cv::Mat& out);
  int framesWritten() const { return written_; }

 private:
  std::filesystem::path dir_;
  double fps_;
  bool write_pngs_;
  cv::VideoWriter video_;
  cv::Mat canvas_;
  int written_ = 0;
  FixationEvent last_fixation_;
  bool have_fixation_ = false;
};

}  // namespace smart
