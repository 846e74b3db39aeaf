// CalibratedHead: a head seen through its calibration file (smart calibrate): each eye's images
// rectified once per frame (FrameRectifier: undistorted into one ideal pinhole camera, rows
// levelled, the right camera's colours mapped to the left's), encoder zero offsets applied to
// angles read and written. In: a HeadBackend and a StereoCalibration. Out: a HeadBackend whose
// images and angles the controller takes as exact.
#pragma once

#include <array>
#include <memory>

#include "calibration/frame_rectifier.h"
#include "calibration/stereo_calibration.h"
#include "head/ground_truth.h"
#include "head/head_backend.h"

namespace smart {

class CalibratedHead final : public HeadBackend {
 public:
  // Throws SmartError when the calibration is for another image size than width x height.
  CalibratedHead(std::unique_ptr<HeadBackend> inner, const StereoCalibration& calibration,
                 int width, int height);

  std::string name() const override { return inner_->name(); }
  HeadState read() override;
  void write(const JointVector& targets) override;
  void grab(StereoFrame& frame) override;
  void wait(double seconds) override { inner_->wait(seconds); }
  void stop() override { inner_->stop(); }
  void placeAt(const JointVector& q) override { inner_->placeAt(toEncoder(q)); }
  JointLimits limits() const override { return limits_; }
  EncoderCalibration encoder() const override { return inner_->encoder(); }
  double baseline() const override { return rectifier_.baseline(); }
  std::vector<LinkOutage> takeLinkOutages() override { return inner_->takeLinkOutages(); }

  // The camera the undistorted images have: square pixels, the calibrated focal length, the
  // principal point at the image centre.
  const PinholeCamera& camera() const { return rectifier_.camera(); }
  // The pixel of the raw (delivered) image that a pixel of the undistorted image shows
  // (continuous coordinates): for the simulator's ground truth of what the controller saw.
  Eigen::Vector2d rawPixel(Eye eye, double u, double v) const {
    return rectifier_.rawPixel(eye, u, v);
  }
  HeadBackend& inner() { return *inner_; }

 private:
  JointVector toEncoder(JointVector q) const;

  std::unique_ptr<HeadBackend> inner_;
  FrameRectifier rectifier_;
  std::array<double, 2> zero_offset_rad_{};
  JointLimits limits_;
};

// The GroundTruth of the inner head for pixels of the undistorted images.
class CalibratedGroundTruth final : public GroundTruth {
 public:
  CalibratedGroundTruth(std::unique_ptr<GroundTruth> inner, const CalibratedHead& head)
      : inner_(std::move(inner)), head_(head) {}
  FixationTruth fixation() const override { return inner_->fixation(); }
  std::string objectOnAxis(Eye eye) const override { return inner_->objectOnAxis(eye); }
  std::string objectAt(Eye eye, double x, double y) const override;
  bool objectInView(Eye eye, const std::string& object) override {
    return inner_->objectInView(eye, object);
  }
  std::optional<ObjectTruth> objectTruth(const std::string& object) const override {
    return inner_->objectTruth(object);
  }

 private:
  std::unique_ptr<GroundTruth> inner_;
  const CalibratedHead& head_;
};

}  // namespace smart
