#include "viewer/head_view.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "saliency/scan_path_drawing.h"
#include "stereo/landmark_selector.h"

namespace smart {
namespace {

constexpr int kStatusLine = 17;
constexpr int kStatusLines = 5;  // the last two are the caller's note
const cv::Scalar kText(230, 230, 230);
const cv::Scalar kMasterColour(0, 255, 255), kSlaveColour(255, 255, 0);
const cv::Scalar kAttendedColour(255, 0, 255);

// The closest point of the two eyes' lines of sight through their landmarks (world frame).
Eigen::Vector3d triangulateInWorld(const StereoFrame& f, const cv::Point2d landmark[2]) {
  Eigen::Vector3d c[2], d[2];
  for (int e = 0; e < 2; ++e) {
    const EyeImage& eye = f.eye(static_cast<Eye>(e));
    const Eigen::Vector2d uv = toContinuousPixel(landmark[e]);
    c[e] = eye.world_T_camera.translation();
    d[e] = (eye.world_T_camera.linear() * eye.camera.ray(uv.x(), uv.y())).normalized();
  }
  // Minimise |c0 + s d0 - c1 - t d1|: the midpoint of the shortest segment between the lines.
  const Eigen::Vector3d w = c[0] - c[1];
  const double b = d[0].dot(d[1]), dd = d[0].dot(w), e = d[1].dot(w);
  const double denom = 1 - b * b;
  const double s = denom > 1e-12 ? (b * e - dd) / denom : 0;
  const double t = denom > 1e-12 ? (e - b * dd) / denom : e;
  return 0.5 * (c[0] + s * d[0] + c[1] + t * d[1]);
}

void label(cv::Mat& tile, const std::string& text) {
  cv::putText(tile, text, {5, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(0, 0, 0), 3,
              cv::LINE_AA);
  cv::putText(tile, text, {5, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.42, kText, 1, cv::LINE_AA);
}

cv::Point rounded(cv::Point2d p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

}  // namespace

HeadViewLayout HeadViewLayout::forEyes(cv::Size eye, bool with_scene) {
  HeadViewLayout l;
  const int scene_h = 2 * eye.height, scene_w = with_scene ? (scene_h * 4 + 2) / 3 : 0;
  for (int e = 0; e < 2; ++e) {
    l.eye[e] = cv::Rect(e * eye.width, 0, eye.width, eye.height);
    l.saliency[e] = cv::Rect(e * eye.width, eye.height, eye.width, eye.height);
  }
  if (with_scene) l.scene = cv::Rect(2 * eye.width, 0, scene_w, scene_h);
  l.size = cv::Size(2 * eye.width + scene_w, scene_h + kStatusLines * kStatusLine + 6);
  l.status = cv::Rect(0, scene_h, l.size.width, l.size.height - scene_h);
  return l;
}

HeadView::HeadView(bool with_scene) : with_scene_(with_scene) {}

void HeadView::onFrame(const FrameView& v) {
  if (frames_ == 0 || v.images->left.color.size() != images_[0].size())
    layout_ = HeadViewLayout::forEyes(v.images->left.color.size(), with_scene_);
  ++frames_;
  last_ = v;
  last_.images = nullptr;
  last_.maps = nullptr;
  last_.regions = nullptr;
  for (int e = 0; e < 2; ++e) {
    v.images->eye(static_cast<Eye>(e)).color.copyTo(images_[e]);
    cameras_[e] = v.images->eye(static_cast<Eye>(e)).camera;
  }
  search_frame_ = v.maps && v.regions;
  if (search_frame_) {
    // The SM as a heat map at the eye's size: drawn once per search frame, kept while verging.
    for (int e = 0; e < 2; ++e) {
      const cv::Mat grey = mapToImage8((*v.maps)[e].saliency, images_[e].size());
      cv::applyColorMap(grey, heat_[e], cv::COLORMAP_JET);
      regions_[e] = (*v.regions)[e].regions;
    }
    saliency_frame_ = v.frame;
  }
  for (int e = 0; e < 2; ++e)
    gaze_.eyes[e] = v.images->eye(static_cast<Eye>(e)).world_T_camera.translation();
  const bool on_landmark = v.tracking || fixation_pending_;
  gaze_.have_estimate = on_landmark && std::isfinite(v.depth_m);
  if (gaze_.have_estimate) gaze_.estimate = triangulateInWorld(*v.images, v.landmark);
  if (fixation_pending_) gaze_.fixated.push_back(gaze_.estimate);
  fixation_pending_ = false;
  if (v.pursuing) {
    if (v.target_seen) measured_.add(v.t, v.target_measured);
    predicted_.add(v.t, v.target_predicted);
  }
}

std::vector<HeadView::TrailPoint> HeadView::recent(const Trail& trail) const {
  std::vector<TrailPoint> out;
  for (int k = trail.count; k >= 1; --k) {
    const TrailPoint& p = trail.points[(trail.next - k + kTrailPoints) % kTrailPoints];
    if (p.t >= last_.t - kPursuitTrailS - 1e-9 && p.t <= last_.t + 1e-9) out.push_back(p);
  }
  return out;
}

std::optional<cv::Point2d> HeadView::projectBasePoint(Eye e,
                                                      const Eigen::Vector3d& base_point) const {
  if (!hasFrame()) return std::nullopt;
  const int i = static_cast<int>(e);
  const Eigen::Vector3d p = last_.base_T_camera[i].inverse() * base_point;
  if (p.z() <= 1e-6) return std::nullopt;
  const Eigen::Vector2d uv = cameras_[i].project(p);
  return toIndexPixel(uv);
}

// The predicted path as an orange line, the measured points as green dots, the newest larger.
void HeadView::drawTrails(cv::Mat& tile, Eye eye) const {
  const cv::Scalar predicted_colour(0, 160, 255), measured_colour(80, 255, 80);
  std::vector<cv::Point> line;
  for (const TrailPoint& p : recent(predicted_))
    if (const auto px = projectBasePoint(eye, p.base_point)) line.push_back(rounded(*px));
  if (line.size() >= 2) cv::polylines(tile, line, false, predicted_colour, 1, cv::LINE_AA);
  const std::vector<TrailPoint> measured = recent(measured_);
  for (size_t k = 0; k < measured.size(); ++k)
    if (const auto px = projectBasePoint(eye, measured[k].base_point))
      cv::circle(tile, rounded(*px), k + 1 == measured.size() ? 3 : 1, measured_colour, cv::FILLED,
                 cv::LINE_AA);
}

void HeadView::onFixation(const FixationEvent& f) {
  last_fixation_ = f;
  ++fixations_;
  fixation_pending_ = true;  // its world point is triangulated on this frame's images
}

void HeadView::onRejection(const RejectionEvent& r) {
  last_rejection_ = r;
  ++rejections_;
}

void HeadView::reset() {
  gaze_.fixated.clear();
  gaze_.have_estimate = false;
  last_fixation_.reset();
  last_rejection_.reset();
  fixation_pending_ = false;
  measured_ = predicted_ = Trail{};
}

std::optional<AttendedPlace> HeadView::attended() const {
  if (!hasFrame()) return std::nullopt;
  if (last_.tracking)
    return AttendedPlace{last_.master, last_.landmark[static_cast<int>(last_.master)]};
  if (search_frame_ && !regions_[0].empty())
    return AttendedPlace{Eye::Left, {regions_[0][0].x, regions_[0][0].y}};
  return std::nullopt;
}

void HeadView::compose(const HeadViewOverlays& o, const cv::Mat* scene, cv::Mat& out) const {
  const HeadViewLayout& l = layout_;
  out.create(l.size, CV_8UC3);
  out.setTo(cv::Scalar(30, 30, 30));
  if (!hasFrame()) return;
  const std::optional<AttendedPlace> place = attended();
  for (int e = 0; e < 2; ++e) {
    const Eye eye = static_cast<Eye>(e);
    const std::string name(kEyeNames[e]);
    cv::Mat tile = out(l.eye[e]);
    images_[e].copyTo(tile);
    if (o.landmark) {
      const cv::Point centre(tile.cols / 2, tile.rows / 2);  // the optical axis
      cv::drawMarker(tile, centre, cv::Scalar(255, 255, 255), cv::MARKER_TILTED_CROSS, 6, 1);
      if (last_.tracking)
        cv::drawMarker(tile, rounded(last_.landmark[e]),
                       eye == last_.master ? kMasterColour : kSlaveColour, cv::MARKER_CROSS, 18, 1);
      if (place && place->eye == eye)
        cv::circle(tile, rounded(place->at), 14, kAttendedColour, 1, cv::LINE_AA);
      drawTrails(tile, eye);
    }
    if (o.labels)
      label(tile, name + " eye" + (last_.tracking && eye == last_.master ? " (master)" : ""));

    cv::Mat sm = out(l.saliency[e]);
    if (heat_[e].empty()) continue;
    if (o.scan_path)
      drawScanPath(heat_[e], regions_[e]).copyTo(sm);
    else
      heat_[e].copyTo(sm);
    if (o.labels)
      label(sm, name + " SM + scan path" +
                    (saliency_frame_ == last_.frame
                         ? std::string()
                         : " (frame " + std::to_string(saliency_frame_) + ")"));
  }
  if (!l.scene.empty()) {
    cv::Mat tile = out(l.scene);
    if (scene && scene->size() == tile.size()) scene->copyTo(tile);
    if (o.labels)
      label(tile, "scene (free camera): lines of sight to the depth estimate; green pins: fixated");
  }

  char line[kStatusLines][256];
  const char* mode = last_.pursuing   ? "pursuing (path: green measured, orange predicted)"
                     : last_.tracking ? "verging"
                                      : "searching";
  if (std::isfinite(last_.depth_m) && last_.tracking)
    std::snprintf(line[0], sizeof line[0],
                  "t %.2f s  frame %d  %s (%s master)  depth estimate %.3f m  fixations %d  "
                  "rejections %d",
                  last_.t, last_.frame, mode,
                  std::string(kEyeNames[static_cast<int>(last_.master)]).c_str(), last_.depth_m,
                  fixations_, rejections_);
  else
    std::snprintf(line[0], sizeof line[0], "t %.2f s  frame %d  %s  fixations %d  rejections %d",
                  last_.t, last_.frame, mode, fixations_, rejections_);
  if (last_fixation_)
    std::snprintf(
        line[1], sizeof line[1], "last fixation #%d: depth %.3f m after %d frames (%.0f ms)%s%s",
        last_fixation_->index, last_fixation_->depth_m, last_fixation_->frames,
        1000 * last_fixation_->convergence_s, last_rejection_ ? "   last rejection: " : "",
        last_rejection_ ? last_rejection_->reason.c_str() : "");
  else
    std::snprintf(line[1], sizeof line[1], "no fixation yet%s%s",
                  last_rejection_ ? "   last rejection: " : "",
                  last_rejection_ ? last_rejection_->reason.c_str() : "");
  const StageTimes& s = last_.times;
  std::snprintf(
      line[2], sizeof line[2],
      "ms: grab %.1f  saliency %.1f  select %.1f  track %.1f  command+physics %.1f  frame %.1f",
      s.grab_ms, s.saliency_ms, s.select_ms, s.track_ms, s.command_ms, s.total_ms);
  const size_t split = note_.find('\n');
  std::snprintf(line[3], sizeof line[3], "%s", note_.substr(0, split).c_str());
  std::snprintf(line[4], sizeof line[4], "%s",
                split == std::string::npos ? "" : note_.substr(split + 1).c_str());
  // Without the scene panel the picture is half as wide: a smaller font keeps the lines in it.
  const double font = l.size.width >= 1200 ? 0.45 : 0.32;
  for (int k = 0; k < kStatusLines; ++k)
    cv::putText(out, line[k], {6, l.status.y + 15 + k * kStatusLine}, cv::FONT_HERSHEY_SIMPLEX,
                font, kText, 1, cv::LINE_AA);
}

}  // namespace smart
