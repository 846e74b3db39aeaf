#include "eval/frame_recorder.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/image_io.h"
#include "saliency/scan_path_drawing.h"

namespace smart {

FrameRecorder::FrameRecorder(const std::filesystem::path& dir, double fps, bool write_pngs)
    : dir_(dir), fps_(fps), write_pngs_(write_pngs) {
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

void FrameRecorder::compose(const FrameView& v, const FixationEvent* last, cv::Mat& out) {
  const cv::Mat& l = v.images->left.color;
  const int w = l.cols, h = l.rows;
  out.create(h + 22, 2 * w, CV_8UC3);
  out.setTo(cv::Scalar(30, 30, 30));
  for (int e = 0; e < 2; ++e) {
    const Eye eye = static_cast<Eye>(e);
    cv::Mat tile = out(cv::Rect(e * w, 0, w, h));
    const cv::Mat& img = v.images->eye(eye).color;
    if (v.maps && v.regions) {
      // Search frame: the SM as a heat map over the image, and the scan path drawn on top.
      cv::Mat heat = mapToImage8((*v.maps)[e].saliency, img.size()), heat_color;
      cv::applyColorMap(heat, heat_color, cv::COLORMAP_JET);
      cv::addWeighted(img, 0.6, heat_color, 0.4, 0, tile);
      drawScanPath(tile, (*v.regions)[e].regions).copyTo(tile);
    } else {
      img.copyTo(tile);
    }
    if (v.tracking) {
      const cv::Point c(static_cast<int>(std::lround(v.landmark[e].x)),
                        static_cast<int>(std::lround(v.landmark[e].y)));
      const cv::Scalar colour = eye == v.master ? cv::Scalar(0, 255, 255) : cv::Scalar(255, 255, 0);
      cv::drawMarker(tile, c, colour, cv::MARKER_CROSS, 18, 1);
    }
    // The optical axis.
    cv::drawMarker(tile, {w / 2, h / 2}, cv::Scalar(255, 255, 255), cv::MARKER_TILTED_CROSS, 6, 1);
  }
  char text[160];
  if (last)
    std::snprintf(text, sizeof text, "t %.2f s  %s  last fixation #%d: %.3f m (%d frames)", v.t,
                  v.tracking ? "verging" : "searching", last->index, last->depth_m, last->frames);
  else
    std::snprintf(text, sizeof text, "t %.2f s  %s", v.t, v.tracking ? "verging" : "searching");
  cv::putText(out, text, {6, h + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(230, 230, 230), 1,
              cv::LINE_AA);
}

void FrameRecorder::onFrame(const FrameView& view) {
  compose(view, have_fixation_ ? &last_fixation_ : nullptr, canvas_);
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
