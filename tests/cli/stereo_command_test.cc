// `smart stereo` end to end on a pair rendered with parallel eyes: every verified landmark lies
// on one row in both images and its triangulated depth is the rendered depth there; bad input is
// refused with one line naming the cause.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/image_io.h"
#include "support/run_smart.h"

namespace smart {
namespace {

using test::runSmart;
using ::testing::HasSubstr;

class StereoCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pair_ = test::makeTempDir("stereo-cli");
    // Rest pose: both eyes look straight ahead, parallel, 0.12 m apart, 50 degrees wide.
    const auto r =
        runSmart({"render", "--scene", (projectDataDir() / "scenes" / "near_far.xml").string(),
                  "--out", pair_});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(pair_); }
  static std::string file(const std::string& name) { return pair_ + "/" + name; }
  static inline std::string pair_;
};

void expectOneLineError(const test::CommandResult& r, const std::string& cause) {
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr(cause));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(StereoCommandTest, LandmarksAreOnOneRowAtTheRenderedDepth) {
  const std::string out = test::makeTempDir("stereo-cli-out");
  const auto r = runSmart({"stereo", "--left", file("left.png"), "--right", file("right.png"),
                           "--baseline", "0.12", "--hfov", "50", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["focal_px"].get<double>(), 160 / std::tan(25 * M_PI / 180), 0.01);
  ASSERT_GE(j["landmarks"].size(), 2u) << r.out;
  const cv::Mat depth_mm = cv::imread(file("left_depth.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth_mm.type(), CV_16UC1);
  for (const auto& l : j["landmarks"]) {
    const double xl = l["left"][0], yl = l["left"][1], xr = l["right"][0], yr = l["right"][1];
    EXPECT_LT(std::abs(yl - yr), 1.0) << l.dump();
    EXPECT_NEAR(l["disparity_px"].get<double>(), xl - xr, 1e-2);
    // Depth along the optical axis, as the depth image has it (depth_m is the distance from the
    // cameras' midpoint). Some pixel next to the landmark has its depth (it may be on an edge).
    const double z = l["z_m"];
    EXPECT_GT(l["depth_m"].get<double>(), z);
    double best = 1e9;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int x = static_cast<int>(std::lround(xl)) + dx,
                  y = static_cast<int>(std::lround(yl)) + dy;
        const double truth = depth_mm.at<uint16_t>(y, x) / 1000.0;
        best = std::min(best, std::abs(z - truth) / truth);
      }
    EXPECT_LT(best, 0.03) << l.dump();
  }
  EXPECT_TRUE(std::filesystem::exists(out + "/landmarks.png"));
  EXPECT_EQ(nlohmann::json::parse(r.out), nlohmann::json::parse([&] {
              std::ifstream in(out + "/landmarks.json");
              return std::string(std::istreambuf_iterator<char>(in), {});
            }()));
  std::filesystem::remove_all(out);
}

TEST_F(StereoCommandTest, RefusesAMissingImage) {
  expectOneLineError(runSmart({"stereo", "--left", file("left.png"), "--right", file("none.png")}),
                     "none.png");
}

TEST_F(StereoCommandTest, RefusesImagesOfDifferentSizes) {
  const cv::Mat small = cv::imread(file("left.png"));
  cv::Mat half;
  cv::resize(small, half, {160, 120});
  cv::imwrite(file("half.png"), half);
  expectOneLineError(runSmart({"stereo", "--left", file("left.png"), "--right", file("half.png")}),
                     "a stereo pair has one size");
}

TEST_F(StereoCommandTest, RefusesAFieldOfViewOutOfRange) {
  expectOneLineError(runSmart({"stereo", "--left", file("left.png"), "--right", file("right.png"),
                               "--hfov", "180"}),
                     "--hfov must be in (1, 179) degrees");
}

TEST_F(StereoCommandTest, EpipolarToleranceIsAnOption) {
  // A pair that is not rectified needs a wider band; zero or less is refused.
  const auto wide = runSmart({"stereo", "--left", file("left.png"), "--right", file("right.png"),
                              "--epipolar-tolerance", "12"});
  ASSERT_EQ(wide.exit_code, 0) << wide.err;
  EXPECT_GE(nlohmann::json::parse(wide.out)["landmarks"].size(), 1u);
  expectOneLineError(runSmart({"stereo", "--left", file("left.png"), "--right", file("right.png"),
                               "--epipolar-tolerance", "0"}),
                     "--epipolar-tolerance must be > 0 px");
}

}  // namespace
}  // namespace smart
