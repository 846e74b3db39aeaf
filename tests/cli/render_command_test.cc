// `smart render` and `smart scene` end to end: files written, and every bad input refused with one
// line naming the cause and a non-zero exit code.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/image_io.h"
#include "support/run_smart.h"

namespace smart {
namespace {

using test::runSmart;
using ::testing::HasSubstr;

const std::string kTableTop = (projectDataDir() / "scenes" / "table_top.xml").string();

void expectOneLineError(const test::CommandResult& r, const std::string& cause) {
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr(cause));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("smart: error: ", 0), 0u) << r.err;
}

TEST(RenderCommand, WritesTheStereoPairDepthSegmentationAndCameraJson) {
  const std::string out = test::makeTempDir("render-cli");
  const auto r = runSmart({"render", "--scene", kTableTop, "--out", out, "--joints",
                           "0.1,0.05,0.02,-0.02", "--width", "640", "--height", "480"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"left.png", "right.png", "left_depth.png", "right_depth.png",
                        "left_seg.png", "right_seg.png", "camera.json"})
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / f)) << f;
  const cv::Mat depth = cv::imread(out + "/left_depth.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16UC1);
  EXPECT_EQ(depth.cols, 640);
  const cv::Mat seg = cv::imread(out + "/left_seg.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(seg.type(), CV_16UC1);

  std::ifstream in(out + "/camera.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_DOUBLE_EQ(j["joints_rad"]["neck_pan"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["cameras"]["left"]["cx"].get<double>(), 320.0);
  EXPECT_NEAR(j["cameras"]["right"]["hfov_deg"].get<double>(), 50.0, 0.05);
  EXPECT_EQ(j["cameras"]["left"]["world_T_camera"]["rotation"].size(), 3u);
  // Every id in the segmentation image is a listed object (or 0).
  std::set<int> ids{0};
  for (const auto& o : j["objects"]) ids.insert(o["id"].get<int>());
  double min_id, max_id;
  cv::minMaxLoc(seg, &min_id, &max_id);
  EXPECT_TRUE(ids.count(static_cast<int>(max_id)));
  EXPECT_GT(max_id, 0) << "objects are visible";
  std::filesystem::remove_all(out);
}

TEST(RenderCommand, RefusesBadInputWithOneLine) {
  const std::string dir = test::makeTempDir("render-bad");
  std::ofstream(dir + "/bad.xml") << "<mujoco><worldbody><geom></worldbody>";
  std::ofstream(dir + "/headless.xml") << "<mujoco><worldbody/></mujoco>";
  const std::string out = dir + "/out";
  expectOneLineError(runSmart({"render", "--scene", dir + "/missing.xml", "--out", out}),
                     "missing.xml: scene file not found");
  expectOneLineError(runSmart({"render", "--scene", dir + "/bad.xml", "--out", out}),
                     "bad.xml: cannot load MJCF");
  expectOneLineError(runSmart({"render", "--scene", dir + "/headless.xml", "--out", out}),
                     "no SMART head");
  expectOneLineError(
      runSmart({"render", "--scene", kTableTop, "--out", out, "--joints", "neck_yaw=0.1"}),
      "unknown joint 'neck_yaw'");
  expectOneLineError(
      runSmart({"render", "--scene", kTableTop, "--out", out, "--joints", "0,0,2,0"}),
      "left_eye_pan: target 2.000000 rad is outside its range");
  expectOneLineError(runSmart({"render", "--scene", kTableTop, "--out", out, "--width", "1280",
                               "--height", "960"}),
                     "above the offscreen buffer 640x480");
  // No EGL: point libglvnd at no vendor library at all.
  expectOneLineError(runSmart({"render", "--scene", kTableTop, "--out", out},
                              {"__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json"}),
                     "no EGL");
  EXPECT_FALSE(std::filesystem::exists(out + "/left.png")) << "nothing written on failure";
  std::filesystem::remove_all(dir);
}

// All or nothing: right.png a folder in --out used to leave the left images written.
TEST(RenderCommand, WritesAllItsFilesOrNone) {
  const std::string out = test::makeTempDir("render-partial");
  std::filesystem::create_directories(out + "/right.png");
  expectOneLineError(runSmart({"render", "--scene", kTableTop, "--out", out}),
                     "right.png: is a folder");
  for (const char* f : {"left.png", "left_depth.png", "left_seg.png", "camera.json"})
    EXPECT_FALSE(std::filesystem::exists(out + "/" + f)) << f;
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 1) << "no temporary left";
  std::filesystem::remove_all(out);
}

TEST(SceneCommand, SameSeedSameFile) {
  const std::string dir = test::makeTempDir("scene-cli");
  ASSERT_EQ(runSmart({"scene", "--seed", "7", "--objects", "9", "--out", dir + "/a.xml"}).exit_code,
            0);
  ASSERT_EQ(runSmart({"scene", "--seed", "7", "--objects", "9", "--out", dir + "/b.xml"}).exit_code,
            0);
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(slurp(dir + "/a.xml"), slurp(dir + "/b.xml"));
  // And the file renders.
  const auto r = runSmart({"render", "--scene", dir + "/a.xml", "--out", dir + "/r"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  expectOneLineError(runSmart({"scene", "--objects", "0", "--out", dir + "/c.xml"}),
                     "--objects must be 1..64");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart

namespace smart {
namespace {

// Through the typical camera: the images are those cameras', and camera.json records the true
// parameters of that render; a bad camera model is one line, and nothing is written.
TEST(RenderCommand, ThroughACameraModelRecordsItsTrueParameters) {
  const std::string out = test::makeTempDir("render-camera");
  const auto r = test::runSmart(
      {"render", "--scene", kTableTop, "--out", out, "--camera", "typical", "--camera-seed", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out + "/camera.json");
  const nlohmann::json info = nlohmann::json::parse(in);
  const nlohmann::json& m = info.at("camera_model");
  EXPECT_EQ(m.at("preset"), "typical");
  EXPECT_EQ(m.at("seed"), 5);
  EXPECT_EQ(m.at("latency_frames"), 1);
  for (const char* eye : {"left", "right"}) {
    const nlohmann::json& e = m.at(eye);
    EXPECT_LT(e.at("distortion").at("k1").get<double>(), -0.2) << eye;
    EXPECT_LE(std::abs(e.at("zero_offset_deg").get<double>()), 0.3) << eye;
    EXPECT_TRUE(e.at("intrinsics_opencv").contains("K")) << eye;
  }
  std::filesystem::remove_all(out);
}

TEST(RenderCommand, RefusesABadCameraModelWritingNothing) {
  const std::string dir = test::makeTempDir("render-bad-camera");
  std::ofstream(dir + "/negative.json") << R"({"preset": "typical", "read_noise_sigma": -1})";
  std::ofstream(dir + "/folds.json") << R"({"k1": -0.7})";
  std::ofstream(dir + "/unknown.json") << R"({"preset": "typical", "k9": 1})";
  const std::string out = dir + "/out";
  expectOneLineError(test::runSmart({"render", "--scene", kTableTop, "--out", out, "--camera",
                                     dir + "/negative.json"}),
                     "camera.model.read_noise_sigma");
  expectOneLineError(test::runSmart({"render", "--scene", kTableTop, "--out", out, "--camera",
                                     dir + "/folds.json"}),
                     "folds the image");
  expectOneLineError(test::runSmart({"render", "--scene", kTableTop, "--out", out, "--camera",
                                     dir + "/unknown.json"}),
                     "camera.model.k9: unknown key");
  expectOneLineError(
      test::runSmart({"render", "--scene", kTableTop, "--out", out, "--camera", "bogus"}),
      "neither a preset (ideal, typical, harsh) nor a camera model file");
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart
