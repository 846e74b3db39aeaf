#include "viewer/frame_recorder.h"

#include <cstdio>

#include "core/error.h"
#include "core/image_io.h"

namespace smart {

FrameRecorder::FrameRecorder(const std::filesystem::path& dir, double fps, const MujocoHead* scene,
                             bool write_pngs)
    : dir_(dir), fps_(fps), write_pngs_(write_pngs), scene_(scene), view_(scene != nullptr) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  require(!ec, "cannot create record folder " + dir_.string() + ": " + ec.message());
}

FrameRecorder::~FrameRecorder() {
  if (!video_.isOpened()) return;
  // The video is written beside its name and renamed when complete.
  video_.release();
  std::error_code ec;
  std::filesystem::rename(dir_ / ".vergence.partial.avi", dir_ / "vergence.avi", ec);
}

void FrameRecorder::onFrame(const FrameView& view) {
  view_.onFrame(view);
  const cv::Rect scene_panel = view_.layout().scene;
  if (scene_ && !camera_)
    camera_ = std::make_unique<SceneCamera>(*scene_, scene_panel.width, scene_panel.height);
  if (camera_) camera_->render(view_.gaze(), scene_image_);
  view_.compose(HeadViewOverlays{}, camera_ ? &scene_image_ : nullptr, canvas_);
  if (!video_.isOpened()) {
    const std::filesystem::path file = dir_ / ".vergence.partial.avi";
    video_.open(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps_, canvas_.size());
    require(video_.isOpened(), "cannot open video " + file.string() + " for writing (MJPG)");
  }
  video_.write(canvas_);
  if (write_pngs_) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", view.frame);
    writePngAtomically(dir_ / name, canvas_);
  }
  ++written_;
}

}  // namespace smart
