#include "stereo/landmark_tracker.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace smart {

double LandmarkTracker::scaled(int px) const { return px * width_ / 320.0; }

void LandmarkTracker::startBlob(const Blob& master_blob, const Blob& slave_blob, int mi) {
  mode_ = Mode::Blob;
  reference_blob_ = anchor_blob_ = master_blob;
  reference_eye_ = mi;
  std::array<Blob, 2> blobs;
  blobs[mi] = master_blob;
  blobs[1 - mi] = slave_blob;
  const std::array<cv::Point2d, 2> p = blobs_.pointsOf(blobs);
  position_[0] = p[0];
  position_[1] = p[1];
  score_[0] = score_[1] = 1;
  extent_px_ = 0.5 * std::hypot(master_blob.box.width, master_blob.box.height);
}

void LandmarkTracker::cutTemplate(const cv::Mat& patch) {
  patch.copyTo(template_);
  template_scale_ = 1;
  ++cuts_;
}

void LandmarkTracker::setTemplateScale(double scale) {
  if (mode_ != Mode::Template || template_.empty() || !std::isfinite(scale)) return;
  scale = std::clamp(scale, 0.25, 4.0);
  if (std::abs(scale / template_scale_ - 1) < 0.03) return;
  const int half = std::max(2, static_cast<int>(std::lround(0.5 * (template_.cols - 1) * scale)));
  const int side = 2 * half + 1;
  if (side == template_.cols) {
    template_scale_ = 1;
  } else {
    cv::resize(template_, scaled_template_, cv::Size(side, side), 0, 0,
               scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    template_scale_ = scale;
  }
  extent_px_ = M_SQRT2 * half;
}

bool LandmarkTracker::start(const std::array<cv::Mat, 2>& images, const StereoLandmark& l,
                            std::string* reason) {
  width_ = images[0].cols;
  const int mi = static_cast<int>(l.master), si = 1 - mi;
  position_[0] = l.position[0];
  position_[1] = l.position[1];
  // A plain face: both eyes find a blob there and the two agree.
  const Blob master_blob = blobs_.find(images[mi], l.position[mi]);
  const Blob slave_blob = blobs_.find(images[si], l.position[si]);
  if (blobsAgree(master_blob, slave_blob)) {
    startBlob(master_blob, slave_blob, mi);
    return true;
  }
  // Otherwise texture: the smallest template with enough contrast (small keeps the background,
  // which has another disparity, out of it).
  const int half_min = static_cast<int>(std::lround(scaled(params_.template_half_min)));
  const int half_max = static_cast<int>(std::lround(scaled(params_.template_half_max)));
  cv::Mat patch;
  for (int half = half_min; half <= half_max; half += 2) {
    patch = centeredPatch(images[mi], l.position[mi], half);
    if (patch.empty() || patchContrast(patch) >= params_.template_min_contrast) break;
  }
  if (patch.empty() || patchContrast(patch) < params_.template_min_contrast) {
    if (reason) *reason = "landmark has neither a plain face nor texture to localise it";
    return false;
  }
  cutTemplate(patch);
  mode_ = Mode::Template;
  score_[0] = score_[1] = l.ncc;
  extent_px_ = M_SQRT2 * (template_.cols / 2);
  return true;
}

bool LandmarkTracker::reanchorInside(const std::array<cv::Mat, 2>& images, Eye master,
                                     const std::array<cv::Point2d, 2>& at, int max_half,
                                     bool to_blob) {
  if (mode_ != Mode::Template) return false;
  const int mi = static_cast<int>(master), si = 1 - mi;
  const int half_min = static_cast<int>(std::lround(scaled(params_.template_half_min)));
  cv::Mat patch;
  for (int half = half_min; half <= max_half; half += 2) {
    patch = centeredPatch(images[mi], at[mi], half);
    if (patch.empty() || patchContrast(patch) >= params_.template_min_contrast) break;
  }
  // An inside smaller than the smallest template (a far ball) holds no template without
  // background: its face's blob is all there is to follow (the loop above does not run).
  if (patch.empty() || patchContrast(patch) < params_.template_min_contrast) {
    if (!to_blob) return false;
    // A plain inside: the object's face is a blob, tracked by its centroid in each eye.
    const Blob master_blob = blobs_.find(images[mi], at[mi]);
    const Blob slave_blob = blobs_.find(images[si], at[si]);
    if (!blobsAgree(master_blob, slave_blob)) return false;
    startBlob(master_blob, slave_blob, mi);
    return true;
  }
  const int shift =
      std::max(1, static_cast<int>(std::lround(scaled(params_.reanchor_structure_shift_px))));
  const cv::Vec2d self = shiftedSelfNcc(images[mi], at[mi], patch.cols / 2, shift, scratch_);
  if (std::max(self[0], self[1]) > params_.reanchor_max_self_ncc) return false;
  const int sx = static_cast<int>(std::lround(scaled(params_.search_x)));
  const int sy = static_cast<int>(std::lround(scaled(params_.search_y)));
  const TemplateMatch in_master = matchTemplateNear(images[mi], patch, at[mi], 1, 1, scratch_);
  const TemplateMatch in_slave = matchTemplateNear(images[si], patch, at[si], sx, sy, scratch_);
  if (!in_master.found || !in_slave.found || in_slave.score < params_.min_ncc) return false;
  cutTemplate(patch);
  position_[mi] = in_master.center;
  position_[si] = in_slave.center;
  score_[mi] = in_master.score;
  score_[si] = in_slave.score;
  extent_px_ = M_SQRT2 * (template_.cols / 2);
  return true;
}

void LandmarkTracker::copyStateFrom(const LandmarkTracker& other) {
  // The blob localizer keeps its own buffer: both trackers are made with the same parameters.
  params_ = other.params_;
  mode_ = other.mode_;
  adaptive_ = other.adaptive_;
  reference_eye_ = other.reference_eye_;
  reference_blob_ = other.reference_blob_;
  anchor_blob_ = other.anchor_blob_;
  other.template_.copyTo(template_);
  other.scaled_template_.copyTo(scaled_template_);
  template_scale_ = other.template_scale_;
  cuts_ = other.cuts_;
  width_ = other.width_;
  for (int e = 0; e < 2; ++e) {
    position_[e] = other.position_[e];
    score_[e] = other.score_[e];
  }
  extent_px_ = other.extent_px_;
}

bool LandmarkTracker::update(const std::array<cv::Mat, 2>& images,
                             const std::array<cv::Point2d, 2>& predicted) {
  return mode_ == Mode::Blob ? updateBlob(images, predicted) : updateTemplate(images, predicted);
}

bool LandmarkTracker::isReferenceFace(const Blob& b) const {
  return blobsAgree(b, reference_blob_) || (adaptive_ && blobsAgree(b, anchor_blob_));
}

Blob LandmarkTracker::findReferenceBlob(const cv::Mat& image, cv::Point2d predicted,
                                        cv::Point2d last) {
  // Seed where the landmark should be now; failing that, where it was.
  Blob b = blobs_.find(image, predicted);
  if (isReferenceFace(b)) return b;
  b = blobs_.find(image, last);
  if (isReferenceFace(b)) return b;
  Blob best;
  const double share = params_.blob_reseed_box_share;
  if (share <= 0) return best;
  const double dx = share * reference_blob_.box.width, dy = share * reference_blob_.box.height;
  double best_d2 = INFINITY;
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) {
      if (i == 0 && j == 0) continue;
      b = blobs_.find(image, predicted + cv::Point2d(i * dx, j * dy));
      if (!isReferenceFace(b)) continue;
      const cv::Point2d d = b.centroid - predicted;
      if (d.dot(d) < best_d2) best_d2 = d.dot(d), best = b;
    }
  return best;
}

bool LandmarkTracker::updateBlob(const std::array<cv::Mat, 2>& images,
                                 const std::array<cv::Point2d, 2>& predicted) {
  std::array<Blob, 2> blobs;
  bool ok = true;
  for (int e = 0; e < 2; ++e) {
    Blob& b = blobs[e];
    b = findReferenceBlob(images[e], predicted[e], position_[e]);
    score_[e] = b.valid ? 1 : 0;
    ok = ok && score_[e] > 0;
  }
  if (!ok) {
    for (int e = 0; e < 2; ++e)
      if (score_[e] > 0) position_[e] = blobs[e].centroid;
    return false;
  }
  // The same point of the face in both eyes, also where one eye sees it cut by an occluder.
  const std::array<cv::Point2d, 2> p = blobs_.pointsOf(blobs);
  position_[0] = p[0];
  position_[1] = p[1];
  extent_px_ = 0.5 * std::hypot(blobs[0].box.width, blobs[0].box.height);
  if (adaptive_) reference_blob_ = blobs[reference_eye_];
  return true;
}

bool LandmarkTracker::updateTemplate(const std::array<cv::Mat, 2>& images,
                                     const std::array<cv::Point2d, 2>& predicted) {
  bool ok = true;
  const int sx = static_cast<int>(std::lround(scaled(params_.search_x)));
  const int sy = static_cast<int>(std::lround(scaled(params_.search_y)));
  for (int e = 0; e < 2; ++e) {
    const TemplateMatch m =
        matchTemplateNear(images[e], activeTemplate(), predicted[e], sx, sy, scratch_);
    score_[e] = m.found ? m.score : -1;
    if (m.found && m.score >= params_.min_ncc)
      position_[e] = m.center;
    else
      ok = false;
  }
  return ok;
}

}  // namespace smart
