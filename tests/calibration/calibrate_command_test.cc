// `smart calibrate` end to end on rendered chessboard pairs: folders and lists calibrate the rig
// they were rendered with; every failure is one line on stderr and leaves no file and no
// temporary; the cameras' arguments are checked before any device is opened.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>

#include "calibration/calibration_file.h"
#include "calibration/synthetic_views.h"
#include "core/image_io.h"
#include "support/run_smart.h"

namespace smart {
namespace {

namespace fs = std::filesystem;
using test::runSmart;
using ::testing::AllOf;
using ::testing::HasSubstr;

// count rendered pairs left01.png/right01.png, ... of the 320x240 pinhole rig into dir, the board
// 0.3-0.55 m away (its squares 10-20 px wide).
void writeRenderedPairs(const fs::path& dir, int count, uint32_t seed) {
  const ChessboardSpec board;
  const test::SyntheticRig rig = test::typicalRig({320, 240}, false);
  int i = 0;
  for (const test::BoardPose& pose : test::randomBoardPoses(rig, board, count, seed, 0.3, 0.55)) {
    const std::string suffix = cv::format("%02d.png", ++i);
    for (int e = 0; e < 2; ++e)
      cv::imwrite((dir / ((e ? "right" : "left") + suffix)).string(),
                  test::renderBoard(rig, e, pose, board));
  }
}

// smart's own error line among what the live mode prints on stderr: its progress, the warnings of
// OpenCV's video backends, and in the sanitizer tree LeakSanitizer's report of what those backends'
// device probing (libusb) never frees.
std::string smartErrorLine(const std::string& err) {
  const size_t at = err.find("smart: error: ");
  return at == std::string::npos ? "" : err.substr(at, err.find('\n', at) - at);
}

class CalibrateCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = test::makeTempDir("calibrate-cli");
    for (const char* d : {"pairs", "three", "blank"}) fs::create_directory(root_ / d);
    writeRenderedPairs(root_ / "pairs", 10, 21);
    writeRenderedPairs(root_ / "three", 3, 4);
    const cv::Mat grey(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
    for (const char* name : {"left_a.jpg", "right_a.jpg", "left_b.jpg", "right_b.jpg"})
      cv::imwrite((root_ / "blank" / name).string(), grey);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  void SetUp() override { out_ = test::makeTempDir("calibrate-cli-out"); }
  void TearDown() override { fs::remove_all(out_); }

  // A failure: exit 1, one line on stderr naming the cause, nothing at all in the output folder.
  void expectFailure(const std::vector<std::string>& args, const std::string& cause) {
    const test::CommandResult r = runSmart(args);
    EXPECT_EQ(r.exit_code, 1) << r.out;
    EXPECT_THAT(r.err, HasSubstr(cause));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(fs::is_empty(out_)) << "something was written into " << out_;
  }
  std::string outFile() const { return (out_ / "calibration.yml").string(); }

  static inline fs::path root_;
  fs::path out_;
};

TEST_F(CalibrateCommandTest, ImagesFolderRecoversTheRenderedRig) {
  const test::CommandResult r =
      runSmart({"calibrate", "--images", (root_ / "pairs").string(), "--board", "9x6", "--square",
                "0.025", "--out", outFile()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, AllOf(HasSubstr("views: 10 used, 0 skipped"), HasSubstr("baseline"),
                           HasSubstr("stereo rms"), HasSubstr("per-view rms"),
                           HasSubstr("left10.png right10.png"), HasSubstr("wrote")));
  const StereoCalibration c = readCalibration(outFile());
  const test::SyntheticRig rig = test::typicalRig({320, 240}, false);
  EXPECT_EQ(c.image_width, 320);
  EXPECT_EQ(c.views, 10);
  EXPECT_NEAR(c.K_left(0, 0), rig.K[0](0, 0), 0.01 * rig.K[0](0, 0));
  EXPECT_NEAR(c.K_right(1, 1), rig.K[1](1, 1), 0.01 * rig.K[1](1, 1));
  EXPECT_NEAR(c.baseline(), 0.12, 0.0024);
  EXPECT_LT(c.rms_px, 0.2);
  EXPECT_THAT(c.source, AllOf(HasSubstr("images "), HasSubstr("pairs (10 of 10 pairs)")));
  EXPECT_EQ(c.created.size(), 20u) << c.created;  // 2026-12-20T18:43:50Z
}

TEST_F(CalibrateCommandTest, ListWithRelativeNamesAndAnUnpairedImage) {
  // The list sits beside the images and names them relative to itself, as stereo_calib.xml does.
  const fs::path list = out_ / "list" / "stereo_calib.xml";
  fs::create_directories(list.parent_path());
  {
    cv::FileStorage fs(list.string(), cv::FileStorage::WRITE);
    fs << "imagelist"
       << "[";
    for (int i = 1; i <= 8; ++i)
      for (const char* side : {"left", "right"}) {
        const std::string name = cv::format("%s%02d.png", side, i);
        fs::copy_file(root_ / "pairs" / name, list.parent_path() / name);
        fs << name;
      }
    fs << "]";
  }
  const std::string out = (out_ / "c.yml").string();
  const test::CommandResult r = runSmart({"calibrate", "--list", list.string(), "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readCalibration(out).views, 8);

  // A folder with one left image more: the pair is skipped and reported, the rest calibrate.
  fs::copy_file(root_ / "three" / "left01.png", list.parent_path() / "left99.png");
  const test::CommandResult folder = runSmart(
      {"calibrate", "--images", list.parent_path().string(), "--out", (out_ / "d.yml").string()});
  ASSERT_EQ(folder.exit_code, 0) << folder.err;
  EXPECT_THAT(folder.out, AllOf(HasSubstr("views: 8 used, 1 skipped"),
                                HasSubstr("left99.png: no right image beside it")));
  EXPECT_THAT(readCalibration(out_ / "d.yml").source, HasSubstr("(8 of 9 pairs)"));
}

TEST_F(CalibrateCommandTest, BlankImagesAreOneLineAndNoFile) {
  expectFailure({"calibrate", "--images", (root_ / "blank").string(), "--out", outFile()},
                "the 9x6 board (inner corners) is in none of the 4 images");
}

TEST_F(CalibrateCommandTest, FewerPairsThanMinViewsSaysBothNumbers) {
  expectFailure({"calibrate", "--images", (root_ / "three").string(), "--out", outFile()},
                "only 3 of 3 pairs are usable (the board in both images); at least 6");
  const test::CommandResult r = runSmart({"calibrate", "--images", (root_ / "three").string(),
                                          "--min-views", "3", "--out", outFile()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(CalibrateCommandTest, SimulatorModesAreCheckedBeforeAnyRender) {
  const std::string scene = (projectDataDir() / "scenes" / "table_top.xml").string();
  expectFailure({"calibrate", "--scene", scene, "--views", "3", "--out", outFile()},
                "--views 3 is below --min-views 6");
  expectFailure({"calibrate", "--images", (root_ / "pairs").string(), "--head", "--out", outFile()},
                "--head needs --calibration FILE (the stereo calibration of the head's cameras) "
                "or the simulator (--scene)");
  expectFailure({"calibrate", "--scene", scene, "--camera", "bogus", "--out", outFile()},
                "neither a preset (ideal, typical, harsh) nor a camera model file");
}

// --head on a running head: its backend's arguments are checked before any port is opened or
// calibration read (the scene stands in for an existing file).
TEST_F(CalibrateCommandTest, RunningHeadModeIsCheckedBeforeTheHeadIsDriven) {
  const std::string scene = (projectDataDir() / "scenes" / "table_top.xml").string();
  const std::vector<std::string> live = {"calibrate", "--head", "--calibration",
                                         scene,       "--out",  outFile()};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = live;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  expectFailure(with({"--cameras", "0,1"}), "--backend serial needs --port DEV");
  expectFailure(with({"--backend", "usb", "--port", "/dev/null"}),
                "--backend 'usb': expected serial or sim");
  expectFailure(with({"--backend", "sim"}),
                "rendered cameras (--backend sim or --cameras sim) need --scene FILE");
  expectFailure(with({"--port", "/dev/null", "--cameras", "0,1", "--scene", scene}),
                "--scene is for rendered cameras");
  expectFailure(with({"--backend", "sim", "--scene", scene, "--distances", "0.8"}),
                "--distances: give at least 2 distances");
  expectFailure(with({"--backend", "sim", "--scene", scene, "--images", scene}),
                "the views come from the head, not --images or --list");
  EXPECT_FALSE(std::filesystem::exists(outFile()));
}

TEST_F(CalibrateCommandTest, OutInAMissingFolderIsRefusedBeforeAnyWork) {
  // --images does not exist either: the --out check comes first.
  expectFailure({"calibrate", "--images", "/nonexistent/pairs", "--out",
                 (out_ / "no" / "such" / "c.yml").string()},
                "--out " + (out_ / "no" / "such" / "c.yml").string() + ": the folder");
  expectFailure({"calibrate", "--images", (root_ / "pairs").string(), "--out", out_.string()},
                "is a folder");
}

TEST_F(CalibrateCommandTest, ImagesOfAnotherSizeAreNamed) {
  const fs::path dir = out_ / "mixed";
  fs::create_directory(dir);
  fs::copy(root_ / "pairs", dir);
  cv::imwrite((dir / "right05.png").string(), cv::Mat(120, 160, CV_8UC1, cv::Scalar(200)));
  const test::CommandResult r =
      runSmart({"calibrate", "--images", dir.string(), "--out", (dir / "c.yml").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, AllOf(HasSubstr("right05.png is 160x120"), HasSubstr("320x240")));
  EXPECT_FALSE(fs::exists(dir / "c.yml"));
}

TEST_F(CalibrateCommandTest, BadBoardAndSquareAreNamed) {
  const std::string pairs = (root_ / "pairs").string();
  expectFailure({"calibrate", "--images", pairs, "--board", "9by6", "--out", outFile()},
                "--board '9by6'");
  expectFailure({"calibrate", "--images", pairs, "--square", "0", "--out", outFile()},
                "--square 0");
  expectFailure({"calibrate", "--images", pairs, "--min-views", "1", "--out", outFile()},
                "--min-views 1");
}

TEST_F(CalibrateCommandTest, ExactlyOneSourceOfImages) {
  const std::string pairs = (root_ / "pairs").string();
  expectFailure({"calibrate", "--out", outFile()}, "exactly one of --images");
  expectFailure({"calibrate", "--images", pairs, "--cameras", "0,1", "--out", outFile()},
                "exactly one of --images");
}

TEST_F(CalibrateCommandTest, CameraArgumentsAreCheckedBeforeOpening) {
  expectFailure({"calibrate", "--cameras", "0", "--out", outFile()}, "--cameras '0'");
  expectFailure({"calibrate", "--cameras", "0,1", "--views", "3", "--out", outFile()},
                "--views 3 is below --min-views 6");
  expectFailure({"calibrate", "--cameras", "0,1", "--timeout", "0", "--out", outFile()},
                "--timeout 0");
}

TEST_F(CalibrateCommandTest, ACameraThatDoesNotOpenIsNamed) {
  const test::CommandResult r =
      runSmart({"calibrate", "--cameras", "/nonexistent/left-camera,/nonexistent/right-camera",
                "--out", outFile()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(smartErrorLine(r.err),
              HasSubstr("cannot open video device '/nonexistent/left-camera'"))
      << r.err;
  EXPECT_TRUE(fs::is_empty(out_));
}

// OpenCV opens an image sequence (left%02d.png) like a camera: the live mode end to end without
// cameras. The ten frames come faster than the half second between kept views (on a fast machine),
// so it keeps the first, runs out of frames and says so; with a tiny --timeout it gives up on time.
TEST_F(CalibrateCommandTest, LiveModeOnImageSequencesGivesUpClearly) {
  const std::string devices = (root_ / "pairs" / "left%02d.png").string() + "," +
                              (root_ / "pairs" / "right%02d.png").string();
  test::CommandResult r = runSmart({"calibrate", "--cameras", devices, "--out", outFile()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("view 1/20 kept"));
  EXPECT_THAT(smartErrorLine(r.err), AllOf(HasSubstr("the left camera gave no frame after "),
                                           HasSubstr("nothing written")))
      << r.err;
  r = runSmart({"calibrate", "--cameras", devices, "--timeout", "0.001", "--out", outFile()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(smartErrorLine(r.err), HasSubstr("views with the board in both images after 0.001 s "
                                               "(--timeout); nothing written"))
      << r.err;
  EXPECT_TRUE(fs::is_empty(out_));
}

}  // namespace
}  // namespace smart
