// huntsAcrossZero: an eye whose error jumps across zero by less than a pixel is on its landmark;
// one still approaching, or hunting by more than a pixel, is not. liesInFixatedRegion: a point
// is a return to a fixated region only within its disc and at its depth.
#include "controllers/convergence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace smart {
namespace {

constexpr double kPixelDeg = 0.167;  // 320 px over a 50-degree field

TEST(HuntsAcrossZero, AlternatingWithinAPixelIsOnTarget) {
  const std::vector<double> e = {1.2, 0.4, 0.099, -0.068, 0.099, -0.068};
  EXPECT_TRUE(huntsAcrossZero(e, 4, kPixelDeg));
}

TEST(HuntsAcrossZero, ASignChangeEveryFewFramesCounts) {
  // Two frames on one side, one on the other: the rendered position steps once the eye has
  // moved far enough.
  const std::vector<double> e = {0.064, 0.064, -0.103, 0.064};
  EXPECT_TRUE(huntsAcrossZero(e, 4, kPixelDeg));
}

TEST(HuntsAcrossZero, ApproachingFromOneSideIsNot) {
  const std::vector<double> e = {0.15, 0.12, 0.09, 0.06};
  EXPECT_FALSE(huntsAcrossZero(e, 4, kPixelDeg));
}

TEST(HuntsAcrossZero, JumpsLargerThanAPixelAreNot) {
  const std::vector<double> e = {0.3, -0.3, 0.3, -0.3};
  EXPECT_FALSE(huntsAcrossZero(e, 4, kPixelDeg));
}

TEST(HuntsAcrossZero, OnlyTheLastFramesCount) {
  const std::vector<double> e = {0.099, -0.068, 0.099, -0.068, 0.5};
  EXPECT_FALSE(huntsAcrossZero(e, 4, kPixelDeg));
  EXPECT_FALSE(huntsAcrossZero(std::vector<double>{0.1, -0.1}, 4, kPixelDeg)) << "too few frames";
}

// A region fixated 1 m ahead of an eye at (0, 0.06, 0), disc of 5 degrees.
const Eigen::Vector3d kEye(0, 0.06, 0), kRegion(1.0, 0.06, 0);
const double kRadius = 5 * M_PI / 180;

Eigen::Vector3d seenAt(double azimuth_deg, double distance) {
  const double a = azimuth_deg * M_PI / 180;
  return kEye + distance * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
}

TEST(LiesInFixatedRegion, AnotherSpotOfTheSameObjectIsAReturn) {
  EXPECT_TRUE(liesInFixatedRegion(kEye, seenAt(3, 1.04), kRegion, kRadius, 0.08));
  EXPECT_TRUE(liesInFixatedRegion(kEye, seenAt(-4, 0.95), kRegion, kRadius, 0.08));
}

TEST(LiesInFixatedRegion, OutsideTheDiscIsNot) {
  EXPECT_FALSE(liesInFixatedRegion(kEye, seenAt(6, 1.0), kRegion, kRadius, 0.08));
}

TEST(LiesInFixatedRegion, AnObjectInFrontOrBehindInsideTheDiscIsNot) {
  // A bottle behind the fixated mug, a near ball in front of a far one.
  EXPECT_FALSE(liesInFixatedRegion(kEye, seenAt(2, 1.17), kRegion, kRadius, 0.08));
  EXPECT_FALSE(liesInFixatedRegion(kEye, seenAt(0, 0.3), kRegion, kRadius, 0.08));
}

TEST(LiesInFixatedRegion, ThePointAtTheEyeIsNot) {
  EXPECT_FALSE(liesInFixatedRegion(kEye, kEye, kRegion, kRadius, 0.08));
}

}  // namespace
}  // namespace smart
