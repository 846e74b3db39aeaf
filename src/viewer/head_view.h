// HeadView: the one picture of what the head sees and does, shared by `smart view` (the window)
// and `smart run --record` (the files): both eye images with the landmark, both saliency maps
// with the scan path, the scene from a free camera, the depth estimate and a status text.
#pragma once

#include <algorithm>
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "controllers/vergence_controller.h"
#include "viewer/scene_camera.h"

namespace smart {

struct HeadViewOverlays {
  bool scan_path = true;  // numbered regions on the saliency maps
  // landmark cross-hairs, optical axes, the attended region, and a pursued target's paths
  bool landmark = true;
  bool labels = true;  // panel names
};

// Where each panel is in the picture: eyes in the top row, their saliency maps below, the scene
// view to their right (2 eye heights tall, 4:3), the status text along the bottom.
struct HeadViewLayout {
  cv::Size size;
  std::array<cv::Rect, 2> eye, saliency;
  cv::Rect scene, status;  // scene is empty without a scene view
  static HeadViewLayout forEyes(cv::Size eye_size, bool with_scene);
};

// The region a person's verdict is about: the master's landmark while verging, else the first
// region of the left eye's scan path on a search frame.
struct AttendedPlace {
  Eye eye = Eye::Left;
  cv::Point2d at;  // image pixels (pixel centres at integers)
};

class HeadView : public VergenceObserver {
 public:
  // The first frame fixes the layout (eye size); with_scene reserves the scene panel.
  explicit HeadView(bool with_scene);

  // Copies what the picture shows (images, the latest maps and scan paths), buffers reused.
  void onFrame(const FrameView& view) override;
  void onFixation(const FixationEvent& f) override;
  void onRejection(const RejectionEvent& r) override;
  // Forgets the fixated places and the last events (the viewer's reset).
  void reset();

  // A pursued target's path over the last kPursuitTrailS: the points measured (seen frames) and
  // predicted (what the command aimed at), head base, with their times.
  struct TrailPoint {
    double t = 0;
    Eigen::Vector3d base_point = Eigen::Vector3d::Zero();
  };
  static constexpr double kPursuitTrailS = 1.5;
  static constexpr int kTrailPoints = 128;  // at 50 Hz, 2.5 s
  // The trail's points no older than kPursuitTrailS before the last frame, oldest first.
  std::vector<TrailPoint> measuredPath() const { return recent(measured_); }
  std::vector<TrailPoint> predictedPath() const { return recent(predicted_); }
  // Where a head-base point is in eye e's image at the last frame's angles (pixel centres at
  // integers); nullopt behind the camera or without a frame.
  std::optional<cv::Point2d> projectBasePoint(Eye e, const Eigen::Vector3d& base_point) const;

  bool hasFrame() const { return frames_ > 0; }
  const HeadViewLayout& layout() const { return layout_; }
  const GazeMarks& gaze() const { return gaze_; }
  const cv::Mat& eyeImage(Eye e) const { return images_[static_cast<int>(e)]; }
  std::optional<AttendedPlace> attended() const;
  // The last two status lines, from the caller (paused, keys, training), split at '\n'.
  void setNote(const std::string& note) { note_ = note; }

  // Draws the picture into out (reused); scene_image (the scene panel's size) may be null.
  void compose(const HeadViewOverlays& overlays, const cv::Mat* scene_image, cv::Mat& out) const;

 private:
  bool with_scene_;
  HeadViewLayout layout_;
  int frames_ = 0;
  FrameView last_;  // its pointers are not kept: only the plain values
  std::array<cv::Mat, 2> images_, heat_;
  std::array<PinholeCamera, 2> cameras_;  // the last frame's intrinsics
  std::array<std::vector<AttendedRegion>, 2> regions_;
  int saliency_frame_ = -1;  // frame of the maps shown
  bool search_frame_ = false;
  GazeMarks gaze_;
  bool fixation_pending_ = false;
  std::optional<FixationEvent> last_fixation_;
  std::optional<RejectionEvent> last_rejection_;
  int fixations_ = 0, rejections_ = 0;
  std::string note_;
  // Rings of the pursuit trails (kTrailPoints each), count and next slot.
  struct Trail {
    std::array<TrailPoint, kTrailPoints> points;
    int count = 0, next = 0;
    void add(double t, const Eigen::Vector3d& p) {
      points[next] = {t, p};
      next = (next + 1) % kTrailPoints;
      count = std::min(count + 1, kTrailPoints);
    }
  };
  std::vector<TrailPoint> recent(const Trail& trail) const;
  void drawTrails(cv::Mat& tile, Eye eye) const;
  Trail measured_, predicted_;
};

}  // namespace smart
