// `smart saliency` and `smart ica-train` end to end: the JSON on stdout, the PNGs of --out, and
// a one-line error with a non-zero exit for each kind of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/image_io.h"
#include "saliency/saliency_params.h"
#include "saliency/synthetic_images.h"
#include "support/run_smart.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

class SaliencyCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTempDir("smart-saliency-cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string png(const std::string& name, const cv::Mat& image) {
    const std::string path = (dir_ / name).string();
    EXPECT_TRUE(cv::imwrite(path, image));
    return path;
  }
  // A failed run: non-zero exit, nothing on stdout, one line on stderr containing expected.
  void expectOneLineError(const std::vector<std::string>& args, const std::string& expected) {
    const test::CommandResult r = test::runSmart(args);
    EXPECT_NE(r.exit_code, 0) << r.out;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  fs::path dir_;
};

TEST_F(SaliencyCommand, PrintsTheJsonOfTheIssue) {
  const std::string image =
      png("disc.png", test::discOnGrey(320, 240, {200, 90}, 14, cv::Scalar(0, 0, 230)));
  const test::CommandResult r =
      test::runSmart({"saliency", image, "--model", "icos", "--regions", "3", "--repeat", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.out.rfind("{\"width\":320,\"height\":240,\"model\":\"icos\",\"ms_median\":", 0), 0u)
      << r.out;
  const auto json = nlohmann::ordered_json::parse(r.out);
  EXPECT_GT(json["ms_median"].get<double>(), 0);
  ASSERT_EQ(json["regions"].size(), 3u);
  int rank = 1;
  for (const auto& region : json["regions"]) {
    std::vector<std::string> keys;
    for (const auto& item : region.items()) keys.push_back(item.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"rank", "x", "y", "radius", "saliency"}));
    EXPECT_EQ(region["rank"].get<int>(), rank++);
  }
  EXPECT_NEAR(json["regions"][0]["x"].get<double>(), 200, 14);
  EXPECT_NEAR(json["regions"][0]["y"].get<double>(), 90, 14);
  EXPECT_NEAR(json["regions"][0]["radius"].get<double>(), 40, 0.01);
}

TEST_F(SaliencyCommand, DefaultModelIsIcosIcaWithTheShippedFilters) {
  const std::string image =
      png("disc.png", test::discOnGrey(160, 120, {50, 60}, 8, cv::Scalar(230, 0, 0)));
  const test::CommandResult r = test::runSmart({"saliency", image});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["model"], "icos-ica");
  EXPECT_EQ(json["regions"].size(), 5u);
}

TEST_F(SaliencyCommand, OutWritesTheSixPictures) {
  const cv::Mat input = test::symmetricAmongClutter(2).image;
  const std::string image = png("field.png", input);
  const fs::path out = dir_ / "out";
  const test::CommandResult r = test::runSmart({"saliency", image, "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"saliency.png", "scanpath.png", "I.png", "C.png", "O.png", "S.png"}) {
    const cv::Mat picture = cv::imread((out / name).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(picture.empty()) << name;
    EXPECT_EQ(picture.size(), input.size()) << name;
  }
  // The scan path is drawn over the image: it differs from the input.
  const cv::Mat drawn = cv::imread((out / "scanpath.png").string());
  EXPECT_GT(cv::norm(drawn, input, cv::NORM_L1), 0);
}

TEST_F(SaliencyCommand, BadImagesGiveOneLineErrors) {
  expectOneLineError({"saliency", (dir_ / "missing.png").string()}, "not found");
  { std::ofstream(dir_ / "garbage.png") << "this is not an image"; }
  expectOneLineError({"saliency", (dir_ / "garbage.png").string()}, "cannot decode");
  { std::ofstream(dir_ / "empty.png"); }
  expectOneLineError({"saliency", (dir_ / "empty.png").string()}, "cannot decode");
  expectOneLineError({"saliency", png("one.png", cv::Mat(1, 1, CV_8UC3, test::kGrey))}, "1x1");
  // One pixel more than the limit (a plain image compresses to a small file).
  expectOneLineError({"saliency", png("huge.png", cv::Mat(4097, 4096, CV_8UC1, cv::Scalar(0)))},
                     "larger than the limit");
}

// Truncated files are refused (a JPEG cut short used to decode with a warning and be used), in
// one line: libpng's and libjpeg's own messages do not reach stderr. A huge image is refused
// from its header, before it is decoded.
TEST_F(SaliencyCommand, TruncatedAndHugeImagesAreRefusedBeforeDecodingInOneLine) {
  const cv::Mat image = test::symmetricAmongClutter(0).image;
  std::vector<unsigned char> jpeg, png_bytes;
  ASSERT_TRUE(cv::imencode(".jpg", image, jpeg));
  ASSERT_TRUE(cv::imencode(".png", image, png_bytes));
  const auto writeCut = [&](const std::string& name, const std::vector<unsigned char>& bytes) {
    std::ofstream(dir_ / name, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), bytes.size() * 2 / 3);
    return (dir_ / name).string();
  };
  expectOneLineError({"saliency", writeCut("cut.jpg", jpeg)}, "truncated JPEG");
  expectOneLineError({"saliency", writeCut("cut.png", png_bytes)}, "cut.png: cannot decode");
  // 20000 x 20000 from the header alone: the rest of the file is never looked at.
  std::vector<unsigned char> header(png_bytes.begin(), png_bytes.begin() + 33);
  for (int at : {16, 20}) {
    header[at] = 0, header[at + 1] = 0, header[at + 2] = 0x4e, header[at + 3] = 0x20;
  }
  header.insert(header.end(), png_bytes.begin() + 33, png_bytes.end());
  {
    std::ofstream(dir_ / "big.png", std::ios::binary)
        .write(reinterpret_cast<const char*>(header.data()), header.size());
  }
  expectOneLineError({"saliency", (dir_ / "big.png").string()},
                     "image is 20000x20000 (header), larger than the limit");
  expectOneLineError({"saliency", dir_.string()}, "is a folder");
}

TEST_F(SaliencyCommand, IcaTrainRefusesFlatImages) {
  const std::string flat = png("flat.png", cv::Mat(120, 160, CV_8UC3, test::kGrey));
  const std::string out = (dir_ / "filters.json").string();
  expectOneLineError({"ica-train", "--images", flat + "," + flat, "--patch-size", "3",
                      "--components", "4", "--out", out},
                     "flat");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(SaliencyCommand, BadFilterFilesGiveOneLineErrors) {
  const std::string image =
      png("disc.png", test::discOnGrey(160, 120, {50, 60}, 8, cv::Scalar(230, 0, 0)));
  expectOneLineError({"saliency", image, "--filters", (dir_ / "none.json").string()}, "not found");
  { std::ofstream(dir_ / "corrupt.json") << "{\"format\": \"smart-ica-filters\", \"vers"; }
  expectOneLineError({"saliency", image, "--filters", (dir_ / "corrupt.json").string()},
                     "invalid JSON");
  std::ifstream shipped(projectDataDir() / "models" / "ica_filters_default.json");
  std::string text((std::istreambuf_iterator<char>(shipped)), {});
  text.replace(text.find("\"version\": 1"), 12, "\"version\": 9");
  { std::ofstream(dir_ / "v9.json") << text; }
  expectOneLineError({"saliency", image, "--filters", (dir_ / "v9.json").string()}, "version 9");
}

TEST_F(SaliencyCommand, IcaTrainWritesAFileTheSaliencyCommandUses) {
  std::vector<std::string> images;
  for (int cell = 0; cell < 3; ++cell)
    images.push_back(
        png("t" + std::to_string(cell) + ".png", test::symmetricAmongClutter(cell).image));
  const std::string filters = (dir_ / "filters.json").string();
  const test::CommandResult train =
      test::runSmart({"ica-train", "--images", images[0] + "," + images[1] + "," + images[2],
                      "--patch-size", "3", "--components", "4", "--out", filters});
  ASSERT_EQ(train.exit_code, 0) << train.err;
  EXPECT_NE(train.out.find("4 filters"), std::string::npos) << train.out;
  const test::CommandResult r =
      test::runSmart({"saliency", images[0], "--filters", filters, "--regions", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["regions"].size(), 2u);
  // A folder works too; an empty folder is refused.
  fs::create_directories(dir_ / "nothing");
  const test::CommandResult empty =
      test::runSmart({"ica-train", "--images", (dir_ / "nothing").string(), "--out", filters});
  EXPECT_NE(empty.exit_code, 0);
  EXPECT_NE(empty.err.find("no image files"), std::string::npos) << empty.err;
}

}  // namespace
}  // namespace smart
