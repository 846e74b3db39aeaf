// The fuzzy ART input of a region (preferenceInput): the centre of the disc's feature maps and
// the pixels' chromaticity; and memories of the older I, O, S, C whole-disc layout are refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/core.hpp>
#include <string>

#include "attention/memory_file.h"
#include "attention/preference_modulator.h"
#include "core/error.h"

namespace smart {
namespace {

namespace fs = std::filesystem;
constexpr int n = kFeaturePatchSide;

// A region of radius 40 at (x, y) in a 320 x 240 image, its roi as the scan path clips it.
AttendedRegion regionAt(double x, double y) {
  AttendedRegion r;
  r.x = x;
  r.y = y;
  r.radius = 40;
  r.roi = cv::Rect(cv::Point(int(x - 40), int(y - 40)), cv::Point(int(x + 41), int(y + 41))) &
          cv::Rect(0, 0, 320, 240);
  return r;
}

float at(const PreferenceInput& in, int map, int v, int u) { return in[(map * n + v) * n + u]; }

TEST(PreferenceInputTest, TakesTheCentreOfTheFeatureMaps) {
  FeaturePatch patch;
  for (int i = 0; i < kFeaturePatchSize; ++i) patch.features[i] = float(i) / kFeaturePatchSize;
  PreferenceInput in;
  static_assert(kPreferenceCentreFraction == 0.4, "the indices below are for 0.4");
  preferenceInput(regionAt(100, 100), patch, in);
  const auto src = [&](int map, int v, int u) { return patch.features[(map * n + v) * n + u]; };
  for (int map = 0; map < kFeaturePatchMaps; ++map) {
    // The centre 0.4 of the disc's square (rows and columns 9..22), each sample about 2.5 times.
    EXPECT_EQ(at(in, map, 0, 0), src(map, 9, 9));
    EXPECT_EQ(at(in, map, 1, 1), src(map, 10, 10));
    EXPECT_EQ(at(in, map, 2, 0), src(map, 10, 9));
    EXPECT_EQ(at(in, map, 31, 31), src(map, 22, 22));
    EXPECT_EQ(at(in, map, 16, 5), src(map, 16, 11));
  }
}

TEST(PreferenceInputTest, ColourMapsAreTheChromaticityOfTheCentre) {
  // Left of x = 160 pure red, right of it dark green; the region straddles the edge.
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(0, 0, 200));
  image(cv::Rect(160, 0, 160, 240)).setTo(cv::Scalar(0, 90, 0));
  const AttendedRegion region = regionAt(160, 120);
  FeaturePatch patch;
  patch.color = image(region.roi);
  PreferenceInput in;
  preferenceInput(region, patch, in);
  constexpr int r = 4, g = 5, b = 6;
  for (int v : {0, 15, 31}) {
    EXPECT_FLOAT_EQ(at(in, r, v, 0), 1.0f);  // x = 144: red, whatever its brightness
    EXPECT_FLOAT_EQ(at(in, g, v, 0), 0.0f);
    EXPECT_FLOAT_EQ(at(in, r, v, 31), 0.0f);  // x = 176: green
    EXPECT_FLOAT_EQ(at(in, g, v, 31), 1.0f);
    EXPECT_FLOAT_EQ(at(in, b, v, 31), 0.0f);
  }
  // Near the image corner the roi is clipped: samples outside the image repeat its border.
  const AttendedRegion corner = regionAt(10, 10);
  patch.color = image(corner.roi);
  preferenceInput(corner, patch, in);
  EXPECT_FLOAT_EQ(at(in, r, 0, 0), 1.0f);
  // Grey pixels, black pixels and images without colour: 1/3 each.
  image.setTo(cv::Scalar(80, 80, 80));
  image(cv::Rect(0, 0, 100, 240)).setTo(cv::Scalar(0, 0, 0));
  patch.color = image(region.roi);
  preferenceInput(region, patch, in);
  EXPECT_FLOAT_EQ(at(in, g, 10, 10), 1.0f / 3);
  patch.color = image(corner.roi);
  preferenceInput(corner, patch, in);
  EXPECT_FLOAT_EQ(at(in, b, 10, 10), 1.0f / 3);
  patch.color = cv::Mat();
  preferenceInput(region, patch, in);
  EXPECT_FLOAT_EQ(at(in, r, 3, 3), 1.0f / 3);
}

TEST(PreferenceInputTest, MemoriesOfTheWholeDiscLayoutAreRefused) {
  EXPECT_EQ(saliencyFeatureLayout().shape().size(), kPreferenceInputSize);
  const FeatureLayout old_layout{{"I", "O", "S", "C"}, 32};  // before the centre and colour maps
  const PreferenceMemory old_memory(old_layout);
  EXPECT_THROW(PreferenceModulator{old_memory}, SmartError);
  const fs::path file =
      fs::temp_directory_path() / ("smart-old-layout-" + std::to_string(::getpid()) + ".art");
  savePreferenceMemory(file, old_memory);
  try {
    loadPreferenceMemory(file, saliencyFeatureLayout());
    ADD_FAILURE() << "loaded a memory of the old layout";
  } catch (const SmartError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("feature layout I,O,S,C 32x32"), std::string::npos) << what;
    EXPECT_NE(what.find(saliencyFeatureLayout().describe()), std::string::npos) << what;
  }
  fs::remove(file);
}

}  // namespace
}  // namespace smart
