// huntsAcrossZero: an eye whose error jumps across zero by less than a pixel is on its landmark;
// one still approaching, or hunting by more than a pixel, is not.
#include "controllers/convergence.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace smart
