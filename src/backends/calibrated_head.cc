#include "backends/calibrated_head.h"

namespace smart {
namespace {

constexpr int kEyePan[2] = {eyePanJoint(Eye::Left), eyePanJoint(Eye::Right)};

}  // namespace

CalibratedHead::CalibratedHead(std::unique_ptr<HeadBackend> inner, const StereoCalibration& c,
                               int width, int height)
    : inner_(std::move(inner)), rectifier_(c, width, height) {
  limits_ = inner_->limits();
  for (int e = 0; e < 2; ++e) {
    zero_offset_rad_[e] = rectifier_.zeroOffsetRad(static_cast<Eye>(e));
    // True pan = encoder + offset: the range the controller may ask for moves with it.
    limits_.lower[kEyePan[e]] += zero_offset_rad_[e];
    limits_.upper[kEyePan[e]] += zero_offset_rad_[e];
  }
}

JointVector CalibratedHead::toEncoder(JointVector q) const {
  for (int e = 0; e < 2; ++e) q[kEyePan[e]] -= zero_offset_rad_[e];
  return q;
}

HeadState CalibratedHead::read() {
  HeadState s = inner_->read();
  for (int e = 0; e < 2; ++e) s.angles[kEyePan[e]] += zero_offset_rad_[e];
  return s;
}

void CalibratedHead::write(const JointVector& targets) {
  limits_.requireWithin(targets);
  inner_->write(inner_->limits().clamp(toEncoder(targets)));
}

void CalibratedHead::grab(StereoFrame& frame) {
  inner_->grab(frame);
  rectifier_.apply(frame);
}

std::string CalibratedGroundTruth::objectAt(Eye eye, double x, double y) const {
  // (x, y): pixel-centre convention of the SM; the raw image's pixel in the same convention.
  const Eigen::Vector2d raw = head_.rawPixel(eye, x + 0.5, y + 0.5);
  return inner_->objectAt(eye, raw.x() - 0.5, raw.y() - 0.5);
}

}  // namespace smart
