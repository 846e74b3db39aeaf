#include "video_stereo_source.h"

#include <array>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"

namespace smart {
namespace {

// The real head's two 1394 cameras through OpenCV. Both are grabbed before either is decoded,
// so the two exposures are as close in time as the drivers allow.
class VideoCaptureStereoSource final : public StereoSource {
 public:
  VideoCaptureStereoSource(const std::string& left, const std::string& right, int width, int height)
      : width_(width), height_(height) {
    const std::array<std::string, 2> names = {left, right};
    for (int e = 0; e < 2; ++e) {
      const std::string& n = names[e];
      const bool index = !n.empty() && n.find_first_not_of("0123456789") == std::string::npos;
      const bool opened = index ? captures_[e].open(std::stoi(n)) : captures_[e].open(n);
      require(opened, "cameras: cannot open video device '" + n + "' for the " +
                          std::string(kEyeNames[e]) + " eye");
      captures_[e].set(cv::CAP_PROP_FRAME_WIDTH, width);
      captures_[e].set(cv::CAP_PROP_FRAME_HEIGHT, height);
    }
  }

  void grab(const JointVector&, double, StereoFrame& frame) override {
    for (int e = 0; e < 2; ++e)
      require(captures_[e].grab(),
              "cameras: the " + std::string(kEyeNames[e]) + " camera gave no frame");
    for (int e = 0; e < 2; ++e) {
      EyeImage& eye = frame.eye(static_cast<Eye>(e));
      require(captures_[e].retrieve(raw_),
              "cameras: cannot decode the " + std::string(kEyeNames[e]) + " frame");
      if (raw_.cols != width_ || raw_.rows != height_)
        cv::resize(raw_, eye.color, cv::Size(width_, height_), 0, 0, cv::INTER_AREA);
      else
        raw_.copyTo(eye.color);
      eye.depth.release();
      eye.segmentation.release();
    }
  }

 private:
  std::array<cv::VideoCapture, 2> captures_;
  cv::Mat raw_;
  int width_, height_;
};

}  // namespace

std::unique_ptr<StereoSource> makeVideoStereoSource(const VideoCameraOptions& options) {
  const size_t comma = options.devices.find(',');
  require(comma != std::string::npos,
          "cameras: '" + options.devices + "' is neither 'sim' nor 'LEFT,RIGHT' video devices");
  return std::make_unique<VideoCaptureStereoSource>(options.devices.substr(0, comma),
                                                    options.devices.substr(comma + 1),
                                                    options.width, options.height);
}

}  // namespace smart
