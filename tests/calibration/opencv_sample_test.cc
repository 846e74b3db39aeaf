// The project's bar on real images: on OpenCV's own stereo pairs (Debian's opencv-doc), smart
// calibrate's RMS reprojection error is within 10 % of what OpenCV's stereo_calib sample reaches
// (lower is fine). The sample is built unmodified from the package (tests/calibration).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "calibration/calibration_file.h"
#include "support/run_smart.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

TEST(OpenCvSample, OurStereoRmsIsWithinTenPercentOfTheSample) {
  const fs::path data = SMART_OPENCV_DATA_DIR;
  const std::string sample = SMART_OPENCV_STEREO_SAMPLE;
  // Not a skip: the comparison is part of the project's bar, and scripts/setup installs it.
  ASSERT_FALSE(sample.empty() || !fs::exists(sample) || !fs::exists(data / "stereo_calib.xml"))
      << "OpenCV's stereo sample or its images are missing (" << data.string()
      << ", the opencv-doc package): run scripts/setup, then configure the build again";

  // The sample reads the list's names relative to its working folder and writes its results
  // there: run it in a copy.
  const fs::path dir = test::makeTempDir("opencv-sample");
  fs::copy_file(data / "stereo_calib.xml", dir / "stereo_calib.xml");
  int images = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(data)) {
    const std::string name = e.path().filename().string();
    const bool pair_image = (name.rfind("left", 0) == 0 || name.rfind("right", 0) == 0) &&
                            name.size() > 4 && name.compare(name.size() - 4, 4, ".jpg") == 0 &&
                            std::isdigit(static_cast<unsigned char>(name[name.size() - 5]));
    if (pair_image) {
      fs::copy_file(e.path(), dir / name);
      ++images;
    }
  }
  ASSERT_EQ(images, 26) << "expected OpenCV's 13 pairs left01..14.jpg, right01..14.jpg in " << data;
  const std::string command = "cd '" + dir.string() + "' && '" + sample +
                              "' -w=9 -h=6 -s=0.025 -nr stereo_calib.xml > sample.txt 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << test::readFileBytes((dir / "sample.txt").string());
  const std::string printed = test::readFileBytes((dir / "sample.txt").string());
  const std::string tag = "done with RMS error=";
  const size_t at = printed.find(tag);
  ASSERT_NE(at, std::string::npos) << printed;
  const double sample_rms = std::stod(printed.substr(at + tag.size()));

  const test::CommandResult r =
      runSmart({"calibrate", "--list", (dir / "stereo_calib.xml").string(), "--board", "9x6",
                "--square", "0.025", "--out", (dir / "ours.yml").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const StereoCalibration ours = readCalibration(dir / "ours.yml");
  EXPECT_EQ(ours.views, 13);
  std::cout << "stereo RMS on OpenCV's 13 pairs: smart calibrate " << ours.rms_px
            << " px, OpenCV's stereo_calib sample " << sample_rms << " px\n";
  RecordProperty("smart_rms_px", std::to_string(ours.rms_px));
  RecordProperty("opencv_sample_rms_px", std::to_string(sample_rms));
  EXPECT_LE(ours.rms_px, 1.10 * sample_rms) << r.out;
  // The same rig: the sample's square is ours, so its baseline should agree (it prints none, but
  // writes extrinsics.yml).
  cv::FileStorage extrinsics((dir / "extrinsics.yml").string(), cv::FileStorage::READ);
  cv::Mat T;
  extrinsics["T"] >> T;
  ASSERT_FALSE(T.empty());
  EXPECT_NEAR(ours.baseline(), cv::norm(T), 0.02 * cv::norm(T));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace smart
