// `smart view` end to end: under a private Xvfb the viewer opens on a scene, steps the loop and
// saves a screenshot of its window that shows both eyes' views; the p/x keys (scripted) train
// the memory, which is saved on exit with the earlier training kept. Without a display it
// refuses and points to `smart run --record`.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "attention/memory_file.h"
#include "attention/preference_modulator.h"
#include "core/find_program.h"
#include "core/image_io.h"
#include "support/run_smart.h"
#include "viewer/head_view.h"
#include "viewer/xvfb_server.h"

namespace smart {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kScene = (projectDataDir() / "scenes" / "near_far.xml").string();

double meanAbsDifference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d.reshape(1))[0];
}

double greyStdDev(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey, mean, stddev);
  return stddev[0];
}

class ViewerUnderXvfb : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!xvfb_.ok()) GTEST_SKIP() << "no X server for the viewer test: " << xvfb_.reason();
    dir_ = test::makeTempDir("viewer");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  test::CommandResult view(std::vector<std::string> args, std::vector<std::string> env = {}) {
    args.insert(args.begin(), {"view", "--scene", kScene});
    env.push_back("DISPLAY=" + xvfb_.display());
    return test::runSmart(args, env);
  }

  test::XvfbServer xvfb_;
  std::string dir_;
};

TEST_F(ViewerUnderXvfb, ScreenshotShowsBothEyeViews) {
  // Twelve frames of the loop, then back to the rest pose and one frame there, overlays off:
  // the eye panels must then show exactly the eyes' images at the rest pose, which `smart
  // render` produces independently.
  const std::string shot = dir_ + "/viewer.png";
  const auto r =
      view({"--script", "step 12; reset; overlays; step; screenshot " + shot + "; quit"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("screenshot: " + shot));
  EXPECT_THAT(r.out, HasSubstr("in 14 control frames")) << "first frame + 12 + 1";
  const auto rest = test::runSmart({"render", "--scene", kScene, "--out", dir_ + "/rest",
                                    "--joints", "0,0,0,0", "--width", "320", "--height", "240"});
  ASSERT_EQ(rest.exit_code, 0) << rest.err;
  const cv::Mat eyes[2] = {cv::imread(dir_ + "/rest/left.png"),
                           cv::imread(dir_ + "/rest/right.png")};

  const cv::Mat window = cv::imread(shot);
  ASSERT_FALSE(window.empty()) << shot;
  const HeadViewLayout layout = HeadViewLayout::forEyes(eyes[0].size(), true);
  ASSERT_EQ(window.size(), layout.size) << "the window shows the picture one to one";
  EXPECT_GT(greyStdDev(window), 20) << "not blank";
  EXPECT_GT(greyStdDev(window(layout.scene)), 10) << "the scene panel shows the scene";
  for (int e = 0; e < 2; ++e) {
    const cv::Mat panel = window(layout.eye[e]);
    EXPECT_GT(greyStdDev(panel), 10) << kEyeNames[e] << " eye panel is not blank";
    const double same = meanAbsDifference(panel, eyes[e]),
                 other = meanAbsDifference(panel, eyes[1 - e]);
    EXPECT_LT(same, 2.0) << kEyeNames[e] << " eye panel differs from the " << kEyeNames[e]
                         << " eye's image";
    EXPECT_LT(same * 3, other) << kEyeNames[e] << " eye panel looks like the other eye's image";
  }
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST_F(ViewerUnderXvfb, KeysAndMouseFromTheXServer) {
  // Real X input (XTEST through xdotool) into the running viewer: space pauses, s saves, a drag
  // on the scene panel orbits the free camera, n steps one frame, q quits.
  if (findProgram("xdotool").empty()) GTEST_SKIP() << "xdotool is not installed (scripts/setup)";
  const std::string shots = dir_ + "/shots";
  fs::create_directories(shots);
  const HeadViewLayout l = HeadViewLayout::forEyes({320, 240}, true);
  const int sx = l.scene.x + l.scene.width / 2, sy = l.scene.y + l.scene.height / 2;
  std::ofstream(dir_ + "/drive.sh")
      << "timeout 120 " << SMART_BINARY_PATH << " view --scene " << kScene << " --screenshot-dir "
      << shots << " &\n"
      << "viewer=$!\n"
      << "wid=$(timeout 60 xdotool search --sync --onlyvisible --name 'SMART head' | head -1)\n"
      << "xdotool windowfocus --sync $wid\n"
      << "sleep 0.7; xdotool key space; sleep 0.7; xdotool key s; sleep 0.7\n"
      << "xdotool mousemove --window $wid " << sx << " " << sy
      << " mousedown 1 mousemove --window $wid " << sx + 40 << " " << sy + 10
      << " mousemove --window $wid " << sx + 80 << " " << sy + 20 << " mouseup 1\n"
      << "sleep 0.7; xdotool key s; sleep 0.7; xdotool key n; sleep 0.7; xdotool key s; sleep 0.7\n"
      << "xdotool key q\n"
      << "wait $viewer\n";
  const std::string command = "DISPLAY=" + xvfb_.display() + " sh " + dir_ + "/drive.sh >" + dir_ +
                              "/out 2>" + dir_ + "/err";
  const int status = std::system(command.c_str());
  ASSERT_EQ(status, 0) << slurp(dir_ + "/err");
  const std::string out = slurp(dir_ + "/out");
  cv::Mat shot[3];
  for (int k = 0; k < 3; ++k) {
    shot[k] = cv::imread(shots + "/smart-view-" + std::to_string(k + 1) + ".png");
    ASSERT_FALSE(shot[k].empty()) << "screenshot " << k + 1 << " of the s key; viewer said:\n"
                                  << out;
    ASSERT_EQ(shot[k].size(), l.size);
  }
  for (int e = 0; e < 2; ++e)
    EXPECT_EQ(meanAbsDifference(shot[0](l.eye[e]), shot[1](l.eye[e])), 0) << "paused: no frame";
  EXPECT_GT(meanAbsDifference(shot[0](l.scene), shot[1](l.scene)), 5) << "the drag orbited";
  EXPECT_GT(meanAbsDifference(shot[1](l.status), shot[2](l.status)), 0) << "n stepped a frame";
  EXPECT_LT(meanAbsDifference(shot[1](l.scene), shot[2](l.scene)), 5)
      << "the camera stays where the drag left it";
}

TEST_F(ViewerUnderXvfb, TrainingKeysTrainTheMemoryAndKeepEarlierTraining) {
  const std::string memory = dir_ + "/memory.smem";
  auto r = view({"--memory", memory, "--script", "step 2; prefer; quit"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("preferred the attended region"));
  PreferenceMemory first = loadPreferenceMemory(memory, saliencyFeatureLayout());
  EXPECT_EQ(first.preferred().categoryCount(), 1);
  EXPECT_EQ(first.refused().categoryCount(), 0);

  r = view({"--memory", memory, "--script", "step 2; reset; step; refuse; quit"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const PreferenceMemory second = loadPreferenceMemory(memory, saliencyFeatureLayout());
  EXPECT_EQ(second.preferred().categoryCount(), 1) << "earlier training kept";
  EXPECT_EQ(second.refused().categoryCount(), 1);

  // A file that is no memory stops the viewer before anything is trained or written.
  const std::string bad = dir_ + "/bad.smem";
  std::ofstream(bad) << "not a memory";
  r = view({"--memory", bad, "--script", "step; prefer; quit"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("bad.smem"));
  std::ifstream in(bad);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "not a memory");
}

TEST_F(ViewerUnderXvfb, SpokenQuestionAboutAFixationTrainsOnTheAnswer) {
  // The head asks about its first fixation (through espeak-ng when installed; no sound card
  // needed); the answer, typed or scripted, trains that region; an answer to no question is
  // ignored.
  const std::string memory = dir_ + "/asked.smem";
  const std::string table_top = (projectDataDir() / "scenes" / "table_top.xml").string();
  const auto r = test::runSmart({"view", "--scene", table_top, "--speak", "--memory", memory,
                                 "--script", "answer y; step 60; answer maybe; answer n; quit"},
                                {"DISPLAY=" + xvfb_.display()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("head: fixation #0"));
  EXPECT_THAT(r.out, HasSubstr("please answer y, n or Enter"));
  EXPECT_THAT(r.out, HasSubstr("refused fixation #"));
  const PreferenceMemory m = loadPreferenceMemory(memory, saliencyFeatureLayout());
  EXPECT_EQ(m.preferred().categoryCount(), 0) << "the early y answered no question";
  EXPECT_EQ(m.refused().categoryCount(), 1);
}

TEST_F(ViewerUnderXvfb, SpeakWithoutEspeakSaysSoAndGoesOn) {
  // A PATH without espeak-ng: the viewer says so once and runs on.
  const auto r = view({"--speak", "--script", "step 3; quit"}, {"PATH=/nonexistent"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("espeak-ng is not installed"));
  EXPECT_THAT(r.out, HasSubstr("in 4 control frames"));
}

TEST_F(ViewerUnderXvfb, BadScriptIsRefusedNamingTheItem) {
  const auto r = view({"--script", "step 2; jump"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("--script: item ' jump': unknown item"));
}

TEST(RunRecord, WritesTheViewersPictureHeadless) {
  // Without any display: the same panels as the window, frame by frame, and a video.
  const std::string dir = test::makeTempDir("record");
  const auto r = test::runSmart({"run", "--scene", kScene, "--fixations", "1", "--max-frames", "3",
                                 "--record", dir, "--width", "160", "--height", "120"},
                                {"DISPLAY", "WAYLAND_DISPLAY"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/vergence.avi"));
  const cv::Mat frame = cv::imread(dir + "/frame_00000.png");
  ASSERT_FALSE(frame.empty());
  const HeadViewLayout layout = HeadViewLayout::forEyes({160, 120}, true);
  ASSERT_EQ(frame.size(), layout.size);
  EXPECT_GT(greyStdDev(frame(layout.scene)), 10) << "the scene panel is rendered";
  for (int e = 0; e < 2; ++e) {
    EXPECT_GT(greyStdDev(frame(layout.eye[e])), 10) << kEyeNames[e];
    EXPECT_GT(greyStdDev(frame(layout.saliency[e])), 10) << kEyeNames[e] << " SM";
  }
  EXPECT_TRUE(fs::exists(dir + "/frame_00002.png"));
  fs::remove_all(dir);
}

TEST(ViewerCommand, WithoutADisplayPointsToRunRecord) {
  const auto r = test::runSmart({"view", "--scene", kScene}, {"DISPLAY", "WAYLAND_DISPLAY"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("smart view needs a display"));
  EXPECT_THAT(r.err, HasSubstr("smart run --record"));
}

}  // namespace
}  // namespace smart
