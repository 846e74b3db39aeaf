// huntsAcrossZero: an eye whose error jumps across zero by less than a pixel is on its landmark;
// one still approaching, or hunting by more than a pixel, is not. ConvergenceMonitor: both eyes
// on the aimed point and still is converged; moving, off vertically or not approaching is not.
#include "controllers/convergence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controllers/test_camera.h"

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

using test::camera320;

// The aimed point `dx` pixels right of the image centre in both eyes, `dy` below in the master.
struct Aimed {
  cv::Point2d position[2];
  Aimed(double dx, double dy) { position[0] = position[1] = {159.5 + dx, 119.5 + dy}; }
};

TEST(ConvergenceMonitor, OnTheAxesAndStillIsConverged) {
  ConvergenceMonitor m(ConvergenceParams{}, 0.02);
  const ConvergenceReading r =
      m.update(camera320(), Aimed(0, 0).position, Eye::Left, JointVector::Zero());
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(r.worstHorizontalDeg(), 0.0);
}

TEST(ConvergenceMonitor, MovingEyesOrAVerticalErrorAreNot) {
  ConvergenceMonitor m(ConvergenceParams{}, 0.02);
  EXPECT_FALSE(m.update(camera320(), Aimed(0, 0).position, Eye::Left, JointVector(0, 0, 0.2, 0))
                   .converged());
  EXPECT_FALSE(
      m.update(camera320(), Aimed(0, 3).position, Eye::Left, JointVector::Zero()).converged())
      << "3 px below: about 0.47 degree";
  // The tilt still moving: converged only if it stays within the bound next frame too.
  EXPECT_FALSE(
      m.update(camera320(), Aimed(0, 1).position, Eye::Left, JointVector(0, 5, 0, 0)).converged());
}

TEST(ConvergenceMonitor, AnEyeHuntingByAPixelIsOnItsLandmarkWhileItMoves) {
  ConvergenceMonitor m(ConvergenceParams{}, 0.02);
  const JointVector moving(0, 0, 0.2, 0.2);
  ConvergenceReading r;
  for (int k = 0; k < 4; ++k)
    r = m.update(camera320(), Aimed(k % 2 ? -0.5 : 0.5, 0).position, Eye::Left, moving);
  EXPECT_TRUE(r.converged());
  m.restart();
  r = m.update(camera320(), Aimed(0.5, 0).position, Eye::Left, moving);
  EXPECT_FALSE(r.converged()) << "restart forgets the history";
}

TEST(ConvergenceMonitor, StillFarOffAfterTheApproachFramesIsGivenUp) {
  const ConvergenceParams p;
  ConvergenceMonitor m(p, 0.02);
  const ConvergenceReading far =
      m.update(camera320(), Aimed(20, 0).position, Eye::Left, JointVector::Zero());
  EXPECT_FALSE(m.notApproaching(p.approach_frames - 1, far));
  EXPECT_TRUE(m.notApproaching(p.approach_frames, far));
  const ConvergenceReading close =
      m.update(camera320(), Aimed(2, 0).position, Eye::Left, JointVector::Zero());
  EXPECT_FALSE(m.notApproaching(p.approach_frames, close));
  EXPECT_TRUE(m.outOfFrames(p.max_frames));
}

}  // namespace
}  // namespace smart
