#include "camera/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace smart {
namespace {

const cv::Size kEye(320, 240);

cv::Mat flatGrey(int level) { return cv::Mat(kEye, CV_8UC3, cv::Scalar::all(level)); }

// Mean and standard deviation of one channel over a rectangle.
void channelStats(const cv::Mat& bgr, cv::Rect rect, int channel, double& mean, double& sigma) {
  std::vector<cv::Mat> planes;
  cv::split(bgr(rect), planes);
  cv::Scalar m, s;
  cv::meanStdDev(planes[channel], m, s);
  mean = m[0];
  sigma = s[0];
}

TEST(CameraSensorModel, NoiseSigmaMatchesReadAndShotNoise) {
  struct Case {
    double read, shot;
    int level;
  };
  for (const Case& c : {Case{2, 0.02, 128}, Case{4, 0.04, 128}, Case{2, 0.02, 40},
                        Case{0, 0.5, 100}, Case{3, 0, 200}}) {
    SensorParams p;
    p.read_noise_sigma = c.read;
    p.shot_noise_gain = c.shot;
    SensorModel sensor(p, kEye, 7);
    cv::Mat img = flatGrey(c.level);
    sensor.apply(img);
    const double expected = std::sqrt(c.read * c.read + c.shot * c.level);
    for (int ch = 0; ch < 3; ++ch) {
      double mean, sigma;
      channelStats(img, cv::Rect(0, 0, 320, 240), ch, mean, sigma);
      EXPECT_NEAR(sigma, expected, 0.1 * expected) << c.read << " " << c.shot << " " << c.level;
      EXPECT_NEAR(mean, c.level, 0.1);
    }
  }
}

TEST(CameraSensorModel, NoiseIsGaussianShaped) {
  SensorParams p;
  p.read_noise_sigma = 10;
  SensorModel sensor(p, kEye, 3);
  cv::Mat img = flatGrey(128);
  sensor.apply(img);
  int within1 = 0, within2 = 0, total = 0;
  const uint8_t* d = img.ptr<uint8_t>(0);
  for (size_t k = 0; k < img.total() * 3; ++k) {
    const double z = (d[k] - 128.0) / 10.0;
    within1 += std::abs(z) <= 1.0;
    within2 += std::abs(z) <= 2.0;
    ++total;
  }
  // |z| <= 1 holds for the integers within 10.5 grey levels: P(|N(0,1)| <= 1.05) = 0.706, and
  // P(|N(0,1)| <= 2.05) = 0.960.
  EXPECT_NEAR(double(within1) / total, 0.706, 0.01);
  EXPECT_NEAR(double(within2) / total, 0.960, 0.005);
}

TEST(CameraSensorModel, MeanIsExposureTimesWhiteBalanceAtTheCentre) {
  SensorParams p;
  p.read_noise_sigma = 2;
  p.shot_noise_gain = 0.02;
  p.vignetting = 0.25;
  p.exposure_gain = 1.1;
  p.white_balance_bgr = {0.97, 1.0, 1.03};
  SensorModel sensor(p, kEye, 11);
  cv::Mat img = flatGrey(150);
  sensor.apply(img);
  for (int ch = 0; ch < 3; ++ch) {
    double mean, sigma;
    channelStats(img, cv::Rect(150, 110, 20, 20), ch, mean, sigma);
    EXPECT_NEAR(mean, 150 * 1.1 * p.white_balance_bgr[ch], 1.0) << ch;
  }
}

TEST(CameraSensorModel, VignettingDarkensTheCornersByTheConfiguredShare) {
  for (double v : {0.25, 0.45}) {
    SensorParams p;
    p.vignetting = v;
    SensorModel sensor(p, kEye, 1);
    cv::Mat img = flatGrey(200);
    sensor.apply(img);
    const double centre = img.at<cv::Vec3b>(120, 160)[1];
    for (cv::Point corner :
         {cv::Point(0, 0), cv::Point(319, 0), cv::Point(0, 239), cv::Point(319, 239)}) {
      const double share = 1.0 - img.at<cv::Vec3b>(corner)[1] / centre;
      EXPECT_NEAR(share, v, 0.02) << v << " at " << corner;
    }
    // Monotone fall-off along the diagonal.
    for (int k = 1; k < 120; ++k) {
      EXPECT_LE(img.at<cv::Vec3b>(120 + k, 160 + k * 4 / 3)[1],
                img.at<cv::Vec3b>(120 + k - 1, 160 + (k - 1) * 4 / 3)[1]);
    }
  }
  EXPECT_DOUBLE_EQ(vignettingFactor(0.25, kEye, 0, 0), 0.75);
  EXPECT_DOUBLE_EQ(vignettingFactor(0.25, kEye, 319, 239), 0.75);
}

TEST(CameraSensorModel, SameSeedSameImageDifferentSeedsDiffer) {
  SensorParams p;
  p.read_noise_sigma = 2;
  p.shot_noise_gain = 0.02;
  SensorModel a(p, kEye, 42), b(p, kEye, 42), c(p, kEye, 43);
  cv::Mat ia = flatGrey(100), ib = flatGrey(100), ic = flatGrey(100);
  a.apply(ia);
  b.apply(ib);
  c.apply(ic);
  EXPECT_EQ(cv::norm(ia, ib, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(ia, ic, cv::NORM_L1), 1e5);
  // Each frame draws fresh noise, the same sequence for the same seed.
  cv::Mat ia2 = flatGrey(100), ib2 = flatGrey(100);
  a.apply(ia2);
  b.apply(ib2);
  EXPECT_EQ(cv::norm(ia2, ib2, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(ia, ia2, cv::NORM_L1), 1e5);
}

TEST(CameraSensorModel, IdentityLeavesTheImageAlone) {
  SensorModel sensor(SensorParams{}, kEye, 1);
  EXPECT_TRUE(sensor.isIdentity());
  cv::Mat img(kEye, CV_8UC3);
  cv::randu(img, 0, 256);
  const cv::Mat before = img.clone();
  sensor.apply(img);
  EXPECT_EQ(cv::norm(img, before, cv::NORM_INF), 0);
  SensorParams p;
  p.exposure_gain = 1.01;
  EXPECT_FALSE(SensorModel(p, kEye, 1).isIdentity());
}

TEST(CameraSensorModel, ApplyWorksInPlaceWithoutReallocating) {
  SensorParams p;
  p.read_noise_sigma = 2;
  SensorModel sensor(p, kEye, 1);
  cv::Mat img = flatGrey(100);
  const uint8_t* data = img.data;
  sensor.apply(img);
  EXPECT_EQ(img.data, data);
  cv::Mat wrong(cv::Size(160, 120), CV_8UC3);
  EXPECT_THROW(sensor.apply(wrong), SmartError);
}

TEST(CameraSensorModel, ValidateRefusesBadValuesNamingTheField) {
  auto message = [](const SensorParams& p) {
    try {
      validate(p, "camera.left");
    } catch (const SmartError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SensorParams p;
  EXPECT_EQ(message(p), "");
  p.read_noise_sigma = -1;
  EXPECT_EQ(message(p).rfind("camera.left.read_noise_sigma must be >= 0", 0), 0u) << message(p);
  p = {};
  p.shot_noise_gain = -0.1;
  EXPECT_NE(message(p).find("camera.left.shot_noise_gain"), std::string::npos);
  p = {};
  p.vignetting = 1.0;
  EXPECT_NE(message(p).find("camera.left.vignetting"), std::string::npos);
  p = {};
  p.white_balance_bgr[2] = 0;
  EXPECT_NE(message(p).find("white_balance_bgr[2]"), std::string::npos);
  p = {};
  p.exposure_gain = NAN;
  EXPECT_NE(message(p).find("exposure_gain"), std::string::npos);
}

}  // namespace
}  // namespace smart
