// The calibration file: every field survives a write and a read exactly, and each kind of bad
// file is refused with one line naming the file and the field; a refused write writes nothing.
#include "calibration/calibration_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>

#include "core/error.h"
#include "core/image_io.h"
#include "support/run_smart.h"

namespace smart {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

StereoCalibration exampleCalibration() {
  StereoCalibration c;
  c.image_width = 640;
  c.image_height = 480;
  c.K_left = cv::Matx33d(533.78123456789, 0, 342.125, 0, 533.7791, 234.99, 0, 0, 1);
  c.K_right = cv::Matx33d(537.0102, 0.01, 327.12, 0, 536.58, 249.86, 0, 0, 1);
  c.D_left = (cv::Mat_<double>(1, 5) << -0.289, 0.0955, 0.00111, -0.000123, 0);
  c.D_right = (cv::Mat_<double>(1, 5) << -0.2891, 0.10495, -0.00054, 0.00024, 1e-3);
  cv::Rodrigues(cv::Vec3d(0.0058, 0.0028, -0.0037), c.R);
  c.T = cv::Vec3d(-0.0832, 0.00093, -0.0001);
  c.rms_px = 0.19703;
  c.views = 13;
  c.right_gain = cv::Vec3d(0.912, 0.9361, 1.0125);
  c.right_offset = cv::Vec3d(-0.1, 0.25, 1.5);
  c.created = "2026-12-20T18:43:50Z";
  c.source = "images /tmp/a b: \"quoted\" (13 of 14 pairs)";
  return c;
}

class CalibrationFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTempDir("calibration-file"); }
  void TearDown() override { fs::remove_all(dir_); }

  // The example's file with one top-level key's block replaced by text ("" removes it).
  fs::path editedFile(const std::string& key, const std::string& text,
                      const StereoCalibration& c = exampleCalibration()) {
    const fs::path good = dir_ / "good.yml";
    writeCalibration(good, c);
    const fs::path edited = dir_ / ("edited_" + key + ".yml");
    std::ofstream(edited) << replaceBlock(test::readFileBytes(good.string()), key, text);
    return edited;
  }

  // A top-level key's block runs from its line to the next line that does not start with a space.
  static std::string replaceBlock(const std::string& yaml, const std::string& key,
                                  const std::string& text) {
    const size_t start = yaml.find("\n" + key + ":");
    EXPECT_NE(start, std::string::npos) << key;
    if (start == std::string::npos) return yaml;
    size_t end = yaml.find('\n', start + 1);
    while (end != std::string::npos && end + 1 < yaml.size() && yaml[end + 1] == ' ')
      end = yaml.find('\n', end + 1);
    return yaml.substr(0, start + 1) + text + (end == std::string::npos ? "" : yaml.substr(end));
  }

  static std::string readError(const fs::path& path) {
    try {
      readCalibration(path);
    } catch (const SmartError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      return what;
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(CalibrationFileTest, RoundTripKeepsEveryField) {
  for (const bool head : {false, true}) {
    StereoCalibration c = exampleCalibration();
    if (head) {
      c.has_head = true;
      c.zero_offset_deg[0] = 1.25;
      c.zero_offset_deg[1] = -0.3333333333333333;
      c.pitch_offset_deg[0] = 0.1;
      c.pitch_offset_deg[1] = -2e-5;
    }
    const fs::path path = dir_ / "c.yml";
    writeCalibration(path, c);
    const StereoCalibration r = readCalibration(path);
    EXPECT_EQ(r.image_width, c.image_width);
    EXPECT_EQ(r.image_height, c.image_height);
    EXPECT_EQ(r.K_left, c.K_left);
    EXPECT_EQ(r.K_right, c.K_right);
    EXPECT_EQ(cv::norm(r.D_left, c.D_left, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(r.D_right, c.D_right, cv::NORM_INF), 0.0);
    EXPECT_EQ(r.D_left.type(), CV_64F);
    EXPECT_EQ(r.D_left.size(), cv::Size(5, 1));
    EXPECT_EQ(r.R, c.R);
    EXPECT_EQ(r.T, c.T);
    EXPECT_EQ(r.rms_px, c.rms_px);
    EXPECT_EQ(r.views, c.views);
    EXPECT_EQ(r.created, c.created);
    EXPECT_EQ(r.source, c.source);
    EXPECT_EQ(r.has_head, head);
    EXPECT_EQ(r.right_gain, c.right_gain);
    EXPECT_EQ(r.right_offset, c.right_offset);
    for (int e = 0; e < 2; ++e) {
      EXPECT_EQ(r.zero_offset_deg[e], c.zero_offset_deg[e]);
      EXPECT_EQ(r.pitch_offset_deg[e], c.pitch_offset_deg[e]);
    }
  }
}

TEST_F(CalibrationFileTest, OpenCvReadsTheFileAsItsOwn) {
  const fs::path path = dir_ / "c.yml";
  writeCalibration(path, exampleCalibration());
  cv::FileStorage fs(path.string(), cv::FileStorage::READ);
  cv::Mat K, T;
  fs["K_left"] >> K;
  fs["T"] >> T;
  EXPECT_EQ(K.at<double>(0, 2), 342.125);
  EXPECT_EQ(T.size(), cv::Size(1, 3));
  EXPECT_EQ(static_cast<int>(fs["image_width"]), 640);
}

TEST_F(CalibrationFileTest, ACalibrationForAnotherImageSizeIsRefused) {
  const StereoCalibration c = exampleCalibration();
  EXPECT_NO_THROW(requireImageSize(c, 640, 480, "c.yml"));
  try {
    requireImageSize(c, 320, 240, "cams/c.yml");
    FAIL() << "accepted 320x240";
  } catch (const SmartError& e) {
    EXPECT_THAT(e.what(),
                AllOf(HasSubstr("cams/c.yml"), HasSubstr("640x480"), HasSubstr("320x240")));
  }
}

TEST_F(CalibrationFileTest, EachBadFieldIsNamed) {
  const std::string matrix2x2 =
      "K_left: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n"
      "   data: [ 500., 0., 0., 500. ]";
  const std::string nan_d =
      "D_left: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
      "   data: [ -0.2, .Nan, 0., 0., 0. ]";
  const std::string not_rotation =
      "R: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [ 1., 0.01, 0., 0., 1., 0., 0., 0., 1. ]";
  const std::string mirror =
      "R: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [ -1., 0., 0., 0., 1., 0., 0., 0., 1. ]";
  const std::string float_k =
      "K_right: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: f\n"
      "   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]";
  const std::string zero_t =
      "T: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n"
      "   data: [ 0., 0., 0. ]";
  const std::string short_d =
      "D_right: !!opencv-matrix\n   rows: 1\n   cols: 4\n   dt: d\n"
      "   data: [ 0., 0., 0., 0. ]";
  const std::string outside =
      "K_left: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [ 500., 0., 700., 0., 500., 240., 0., 0., 1. ]";
  const std::string negative_f =
      "K_left: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [ -500., 0., 320., 0., 500., 240., 0., 0., 1. ]";
  const struct {
    std::string key, text, field, why;
  } cases[] = {
      {"K_left", "", "K_left", "missing key"},
      {"source", "", "source", "missing key"},
      {"K_left", matrix2x2, "K_left", "3x3"},
      {"K_right", float_k, "K_right", "dt: d"},
      {"D_left", nan_d, "D_left", "non-finite"},
      {"D_right", short_d, "D_right", "1x5"},
      {"R", not_rotation, "R", "not a rotation"},
      {"R", mirror, "R", "not a rotation"},
      {"T", zero_t, "T", "|T| is 0"},
      {"K_left", outside, "K_left", "outside the 640x480 image"},
      {"K_left", negative_f, "K_left", "> 0"},
      {"image_width", "image_width: 0", "image_width", "> 0"},
      {"image_height", "image_height: 240.5", "image_height", "integer"},
      {"rms_px", "rms_px: fine", "rms_px", "number"},
      {"views", "views: [ 1 ]", "views", "integer"},
  };
  for (const auto& c : cases) {
    const fs::path file = editedFile(c.key, c.text);
    EXPECT_THAT(readError(file),
                AllOf(HasSubstr(file.string()), HasSubstr(c.field + ":"), HasSubstr(c.why)))
        << c.key << " <- '" << c.text << "'";
  }
}

TEST_F(CalibrationFileTest, OneHeadOffsetWithoutTheOtherIsRefused) {
  StereoCalibration c = exampleCalibration();
  c.has_head = true;
  EXPECT_THAT(readError(editedFile("head_pitch_offset_deg", "", c)),
              HasSubstr("head_pitch_offset_deg: missing key"));
}

TEST_F(CalibrationFileTest, AFileThatIsNotFileStorageIsRefused) {
  const std::string texts[] = {"this is not a calibration { ] : :\n", "", "\x89PNG\r\n\x1a\n\0\0",
                               "<?xml version=\"1.0\"?>\n<opencv_storage>\n<a>1</b>\n"};
  int i = 0;
  for (const std::string& text : texts) {
    const fs::path file = dir_ / ("garbage" + std::to_string(i++) + ".yml");
    std::ofstream(file, std::ios::binary) << text;
    EXPECT_THAT(readError(file), AllOf(HasSubstr(file.string()), HasSubstr("FileStorage")))
        << "'" << text << "'";
  }
  EXPECT_THAT(readError(dir_ / "absent.yml"), HasSubstr("absent.yml"));
}

// What the fuzzer found (tests/fuzz): a matrix declaring 100000000 rows made OpenCV allocate
// 48 GB before its size was checked; a malformed key line made OpenCV's parser throw
// std::length_error past the reader's cv::Exception handler (the process aborted); a file of
// several YAML documents made OpenCV assert on a document that is not a map while looking up a
// key (an error without the file's name).
TEST_F(CalibrationFileTest, WhatTheFuzzerFoundIsRefusedInOneLine) {
  const fs::path huge = editedFile("T",
                                   "T: !!opencv-matrix\n   rows: 100000000\n   cols: 1\n   dt: d\n"
                                   "   data: [ 0.1 ]");
  EXPECT_THAT(readError(huge), AllOf(HasSubstr("T: expected a 3x1"), HasSubstr("100000000x1")));
  const fs::path found = projectDataDir() / "tests/fuzz/corpus/calibration_file";
  for (const char* name : {"found_length_error.yml", "found_huge_matrix.yml"})
    EXPECT_THAT(readError(found / name), HasSubstr(name));
  // Kept out of the fuzzer's corpus: its mutations reach OpenCV's parser loop (below) often.
  const fs::path documents = projectDataDir() / "tests/fuzz/known/calibration_second_document.yml";
  EXPECT_THAT(readError(documents), AllOf(HasSubstr("calibration_second_document.yml"),
                                          HasSubstr("more than one YAML document")));
  // 1.5 kB of several documents that OpenCV's parser took 2 s on (under the sanitizers): refused
  // from its "---" lines before OpenCV parses it.
  const fs::path slow = projectDataDir() / "tests/fuzz/known/calibration_slow_documents.yml";
  const auto slow_start = std::chrono::steady_clock::now();
  EXPECT_THAT(readError(slow), AllOf(HasSubstr("calibration_slow_documents.yml"),
                                     HasSubstr("more than one YAML document")));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - slow_start).count(),
            0.5);
  // A file far larger than a calibration is refused before it is parsed.
  const fs::path large = dir_ / "large.yml";
  std::ofstream(large) << "%YAML:1.0\n---\n# " << std::string(kMaxCalibrationFileBytes, 'x');
  EXPECT_THAT(readError(large), HasSubstr("large.yml"));
  // An 80-byte file OpenCV 4.6's YAML parser loops on forever: refused after the parse timeout.
  const fs::path loop = projectDataDir() / "tests/fuzz/known/opencv_filestorage_yaml_loop.yml";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THAT(readError(loop), AllOf(HasSubstr("opencv_filestorage_yaml_loop.yml"),
                                     HasSubstr("did not finish within 2.0 s")));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 4);
}

TEST_F(CalibrationFileTest, ARefusedWriteWritesNothing) {
  StereoCalibration c = exampleCalibration();
  c.R(0, 0) = 2;
  EXPECT_THROW(writeCalibration(dir_ / "bad.yml", c), SmartError);
  c = exampleCalibration();
  c.D_left = cv::Mat::zeros(1, 4, CV_64F);
  EXPECT_THROW(writeCalibration(dir_ / "bad.yml", c), SmartError);
  EXPECT_TRUE(fs::is_empty(dir_));
}

// Every evaluation that takes --calibration refuses one for another image size before any work:
// one line naming the file and both sizes, and no output folder.
TEST_F(CalibrationFileTest, EvaluationsRefuseACalibrationOfAnotherSizeBeforeAnyWork) {
  const fs::path file = dir_ / "vga.yml";
  writeCalibration(file, exampleCalibration());  // 640x480; the evaluations render 320x240
  for (const char* eval : {"table1", "table2", "popout", "vergence"}) {
    const fs::path out = dir_ / (std::string("out-") + eval);
    const test::CommandResult r =
        test::runSmart({"eval", eval, "--calibration", file.string(), "--out", out.string()});
    EXPECT_NE(r.exit_code, 0) << eval;
    EXPECT_THAT(r.err, AllOf(HasSubstr(file.string()), HasSubstr("640x480"), HasSubstr("320x240")))
        << eval;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << eval << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << eval;
  }
}

}  // namespace
}  // namespace smart
