// SaliencyMapBuilder on synthetic images: what wins, symmetry's effect, determinism, scale and
// grey input, and the errors for bad input.
#include "saliency/saliency_map_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "saliency/scan_path.h"
#include "saliency/synthetic_images.h"

namespace smart {
namespace {

SaliencyMaps mapsOf(const cv::Mat& image, SaliencyModel model) {
  SaliencyParams params;
  params.model = model;
  SaliencyMapBuilder builder(params);
  SaliencyMaps maps;
  builder.compute(image, maps);
  return maps;
}

// Rank (1-based) of the first region within max_distance of target, or 0 when none is.
int rankNear(const std::vector<AttendedRegion>& regions, cv::Point2d target, double max_distance) {
  for (const AttendedRegion& r : regions)
    if (std::hypot(r.x - target.x, r.y - target.y) <= max_distance) return r.rank;
  return 0;
}

TEST(SaliencyMapBuilder, ColourDiscOnGreyIsRegionOne) {
  const cv::Point2d centre(210, 70);
  const cv::Mat image = test::discOnGrey(320, 240, centre, 14, cv::Scalar(0, 0, 230));
  for (SaliencyModel model : {SaliencyModel::Ico, SaliencyModel::Icos, SaliencyModel::IcosIca}) {
    const SaliencyMaps maps = mapsOf(image, model);
    const auto regions = computeScanPath(maps, 3, ScanPathParams{});
    ASSERT_FALSE(regions.empty()) << saliencyModelName(model);
    EXPECT_EQ(regions[0].rank, 1);
    // On the disc (Eq. 1's filters respond most on its rim, the other models nearer its centre).
    EXPECT_LE(std::hypot(regions[0].x - centre.x, regions[0].y - centre.y), 14)
        << saliencyModelName(model);
  }
}

TEST(SaliencyMapBuilder, MapsAreAtQuarterScaleInTheDocumentedRange) {
  const cv::Mat image = test::discOnGrey(320, 240, {100, 100}, 20, cv::Scalar(230, 40, 0));
  const SaliencyMaps maps = mapsOf(image, SaliencyModel::Icos);
  for (const cv::Mat* m :
       {&maps.intensity, &maps.color, &maps.orientation, &maps.symmetry, &maps.saliency}) {
    EXPECT_EQ(m->size(), cv::Size(80, 60));
    EXPECT_EQ(m->type(), CV_32FC1);
    double lo = 0, hi = 0;
    cv::minMaxLoc(*m, &lo, &hi);
    EXPECT_GE(lo, 0.0);
    EXPECT_LE(hi, 1.0 + 1e-6);
  }
  EXPECT_EQ(maps.image_size, image.size());
  EXPECT_GT(cv::norm(maps.color, cv::NORM_INF), 0.5);  // a strongly coloured disc
}

TEST(SaliencyMapBuilder, SymmetricShapeRanksHigherWithIcosThanIco) {
  // The same field with the plus sign in each of the six cells: on average (and never worse)
  // the symmetric shape comes earlier in the icos scan path than in the ico one.
  int ico_total = 0, icos_total = 0;
  for (int cell = 0; cell < 6; ++cell) {
    const test::ShapeField field = test::symmetricAmongClutter(cell);
    const auto ico = computeScanPath(mapsOf(field.image, SaliencyModel::Ico), 6, ScanPathParams{});
    const auto icos =
        computeScanPath(mapsOf(field.image, SaliencyModel::Icos), 6, ScanPathParams{});
    const int ico_rank = rankNear(ico, field.symmetric_centre, 30);
    const int icos_rank = rankNear(icos, field.symmetric_centre, 30);
    ASSERT_GT(icos_rank, 0) << "cell " << cell;
    const int ico_effective = ico_rank == 0 ? 7 : ico_rank;
    EXPECT_LE(icos_rank, ico_effective) << "cell " << cell;
    ico_total += ico_effective;
    icos_total += icos_rank;
  }
  EXPECT_LT(icos_total, ico_total);
}

TEST(SaliencyMapBuilder, ScanPathOnAUniformTextureKeepsOffTheImageBorder) {
  // A stationary texture has no salient place; the border strip within 12 px is 17 % of a
  // 320x240 image. Without the CSD maps' border fade, half the areas sat on the border (filters
  // there see padding, not the scene).
  int on_border = 0, areas = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    cv::RNG rng(seed);
    cv::Mat grey(240, 320, CV_8UC1), image;
    rng.fill(grey, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(grey, grey, cv::Size(0, 0), 1.5);
    cv::cvtColor(grey, image, cv::COLOR_GRAY2BGR);
    for (SaliencyModel model : {SaliencyModel::Ico, SaliencyModel::Icos})
      for (const AttendedRegion& r : computeScanPath(mapsOf(image, model), 5, ScanPathParams{})) {
        ++areas;
        on_border += r.x < 12 || r.y < 12 || r.x >= 308 || r.y >= 228;
      }
  }
  ASSERT_EQ(areas, 40);
  EXPECT_LE(on_border, 6) << on_border << " of 40 areas within 12 px of the border";
}

TEST(SaliencyMapBuilder, SameInputSameOutput) {
  const test::ShapeField field = test::symmetricAmongClutter(4);
  SaliencyMapBuilder builder(SaliencyParams{});
  SaliencyMaps first, second;
  builder.compute(field.image, first);
  builder.compute(field.image, second);
  EXPECT_EQ(cv::norm(first.saliency, second.saliency, cv::NORM_INF), 0.0);
  SaliencyMaps fresh = mapsOf(field.image, SaliencyModel::IcosIca);
  EXPECT_EQ(cv::norm(first.saliency, fresh.saliency, cv::NORM_INF), 0.0);
  const auto a = computeScanPath(first, 5, ScanPathParams{});
  const auto b = computeScanPath(fresh, 5, ScanPathParams{});
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].saliency, b[i].saliency);
  }
}

TEST(SaliencyMapBuilder, ReusesItsOutputBuffersBetweenFramesOfOneSize) {
  SaliencyMapBuilder builder(SaliencyParams{});
  SaliencyMaps maps;
  builder.compute(test::symmetricAmongClutter(0).image, maps);
  const std::vector<const uchar*> before = {maps.intensity.data, maps.color.data,
                                            maps.orientation.data, maps.symmetry.data,
                                            maps.saliency.data};
  builder.compute(test::symmetricAmongClutter(3).image, maps);
  const std::vector<const uchar*> after = {maps.intensity.data, maps.color.data,
                                           maps.orientation.data, maps.symmetry.data,
                                           maps.saliency.data};
  EXPECT_EQ(before, after);
}

TEST(SaliencyMapBuilder, TopRegionKeepsItsRelativePositionWhenScaledByTwo) {
  const cv::Point2d centre(90, 160);
  const double radius = 12;
  const cv::Mat small = test::discOnGrey(320, 240, centre, radius, cv::Scalar(20, 200, 20));
  cv::Mat large;
  cv::resize(small, large, cv::Size(640, 480), 0, 0, cv::INTER_LINEAR);
  for (SaliencyModel model : {SaliencyModel::Ico, SaliencyModel::Icos, SaliencyModel::IcosIca}) {
    const auto a = computeScanPath(mapsOf(small, model), 1, ScanPathParams{});
    const auto b = computeScanPath(mapsOf(large, model), 1, ScanPathParams{});
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    // Both on the disc, and at the same relative position to within the disc's radius.
    EXPECT_LE(std::hypot(a[0].x - centre.x, a[0].y - centre.y), radius) << saliencyModelName(model);
    EXPECT_LE(std::hypot(b[0].x - 2 * centre.x, b[0].y - 2 * centre.y), 2 * radius)
        << saliencyModelName(model);
    EXPECT_LE(std::hypot(a[0].x / 320 - b[0].x / 640, a[0].y / 240 - b[0].y / 480), radius / 320)
        << saliencyModelName(model);
    EXPECT_NEAR(b[0].radius, 2 * a[0].radius, 1e-9);
  }
}

TEST(SaliencyMapBuilder, GreyInputWorksAndHasNoColourConspicuity) {
  cv::Mat grey(240, 320, CV_8UC1, cv::Scalar(128));
  cv::circle(grey, {240, 180}, 15, cv::Scalar(250), cv::FILLED);
  const SaliencyMaps maps = mapsOf(grey, SaliencyModel::IcosIca);
  EXPECT_EQ(cv::countNonZero(maps.color), 0);
  const auto regions = computeScanPath(maps, 1, ScanPathParams{});
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_LE(std::hypot(regions[0].x - 240, regions[0].y - 180), 15);  // on the disc
  // The same picture as BGR gives the same intensity map.
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  EXPECT_LT(cv::norm(maps.intensity, mapsOf(bgr, SaliencyModel::IcosIca).intensity, cv::NORM_INF),
            1e-4)
      << "grey and BGR intensity maps differ";
}

TEST(SaliencyMapBuilder, FlatImageHasNoSalientRegion) {
  const cv::Mat flat(240, 320, CV_8UC3, test::kGrey);
  const SaliencyMaps maps = mapsOf(flat, SaliencyModel::Icos);
  EXPECT_EQ(cv::countNonZero(maps.saliency), 0);
  EXPECT_TRUE(computeScanPath(maps, 3, ScanPathParams{}).empty());
}

TEST(SaliencyMapBuilder, BadInputThrowsNamingTheProblem) {
  SaliencyMapBuilder builder(SaliencyParams{});
  SaliencyMaps maps;
  auto message = [&](const cv::Mat& image) {
    try {
      builder.compute(image, maps);
    } catch (const SmartError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(cv::Mat()).find("empty"), std::string::npos);
  EXPECT_NE(message(cv::Mat(1, 1, CV_8UC3, test::kGrey)).find("1x1"), std::string::npos);
  EXPECT_NE(message(cv::Mat(240, 320, CV_32FC3)).find("8-bit"), std::string::npos);
  EXPECT_NE(message(cv::Mat(4097, 4096, CV_8UC1, cv::Scalar(0))).find("larger than the limit"),
            std::string::npos);
  // The smallest accepted size works.
  EXPECT_EQ(message(cv::Mat(kMinSaliencyImageSide, kMinSaliencyImageSide, CV_8UC3, test::kGrey)),
            "no error");
}

TEST(SaliencyMapBuilder, ModelNamesRoundTrip) {
  for (SaliencyModel m : {SaliencyModel::Ico, SaliencyModel::Icos, SaliencyModel::IcosIca})
    EXPECT_EQ(parseSaliencyModel(saliencyModelName(m)), m);
  EXPECT_THROW(parseSaliencyModel("icosa"), SmartError);
}

}  // namespace
}  // namespace smart
