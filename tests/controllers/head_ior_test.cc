// HeadIor: places expire, relieve forgets temporaries before fixations, a converged point is a
// return only inside a fixated region's disc and at its depth, and a place inhibits the scan
// path where it projects. liesInFixatedRegion, projectToEye and pointAlongSight underneath.
#include "controllers/head_ior.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "controllers/test_camera.h"
#include "saliency/saliency_map_builder.h"

namespace smart {
namespace {

using test::camera320;

TEST(HeadIor, TemporaryPlacesExpireAndFixationsStay) {
  HeadIor ior(HeadKinematics{}, IorParams{});
  ior.add({1, 0, 1.2}, 0.1, INFINITY, 0);
  ior.addTemporary({1, 0.3, 1.2}, 0.1, 5.0);
  ior.expire(5.5);
  EXPECT_EQ(ior.places().size(), 2u) << "masked for IorParams::rejected_s = 1 s";
  ior.expire(6.0);
  ASSERT_EQ(ior.places().size(), 1u);
  EXPECT_EQ(ior.places()[0].fixation, 0);
}

TEST(HeadIor, RelieveForgetsTheTemporaryPlacesFirstThenTheOldest) {
  HeadIor ior(HeadKinematics{}, IorParams{});
  ior.add({1, 0, 1.2}, 0.1, INFINITY, 0);
  ior.add({1, 0.2, 1.2}, 0.1, INFINITY, 1);
  ior.addTemporary({1, 0.3, 1.2}, 0.1, 5.0);
  ior.relieve();
  ASSERT_EQ(ior.places().size(), 2u);
  ior.relieve();
  ASSERT_EQ(ior.places().size(), 1u);
  EXPECT_EQ(ior.places()[0].fixation, 1) << "the oldest fixation goes first";
}

TEST(HeadIor, AReturnIsAPointInAFixatedRegionNotInATemporaryOne) {
  const HeadKinematics k;
  const PinholeCamera cam = camera320();
  const JointVector q = JointVector::Zero();
  HeadIor ior(k, IorParams{});
  const Eigen::Vector3d fixated =
      pointAlongSight(k, cam, Eye::Left, q, {159.5, 119.5}, 1.0);  // straight ahead, 1 m
  ior.addTemporary(pointAlongSight(k, cam, Eye::Left, q, {40, 119.5}, 1.0), 0.1, 0);
  EXPECT_EQ(ior.fixatedRegionAt(Eye::Left, q, fixated), nullptr) << "no fixation yet";
  ior.add(fixated, 5 * M_PI / 180, INFINITY, 3);
  const Eigen::Vector3d nearby = pointAlongSight(k, cam, Eye::Left, q, {170, 119.5}, 1.02);
  const IorPlace* r = ior.fixatedRegionAt(Eye::Left, q, nearby);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->fixation, 3);
  EXPECT_EQ(
      ior.fixatedRegionAt(Eye::Left, q, pointAlongSight(k, cam, Eye::Left, q, {170, 119.5}, 1.5)),
      nullptr)
      << "behind the fixated region";
}

TEST(HeadIor, ProjectionAndLineOfSightAreInverse) {
  const HeadKinematics k;
  const PinholeCamera cam = camera320();
  const JointVector q(0.1, 0.05, -0.08, 0.02);
  for (const Eye eye : {Eye::Left, Eye::Right}) {
    const Eigen::Vector3d p = pointAlongSight(k, cam, eye, q, {211.25, 37.5}, 2.0);
    const auto px = projectToEye(k, cam, eye, q, p);
    ASSERT_TRUE(px.has_value());
    EXPECT_NEAR(px->x, 211.25, 1e-9);
    EXPECT_NEAR(px->y, 37.5, 1e-9);
    EXPECT_FALSE(projectToEye(k, cam, eye, q, k.baseTcamera(eye, q) * Eigen::Vector3d(0, 0, -1)))
        << "behind the camera";
  }
}

TEST(HeadIor, APlaceInhibitsTheScanPathWhereItProjects) {
  // Two bright discs on grey; the left one attended first without IOR.
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::circle(image, {80, 120}, 18, cv::Scalar(20, 20, 250), cv::FILLED);
  cv::circle(image, {240, 120}, 14, cv::Scalar(250, 60, 20), cv::FILLED);
  SaliencyParams sp;
  sp.model = SaliencyModel::Ico;
  SaliencyMapBuilder builder(sp);
  SaliencyMaps maps;
  builder.compute(image, maps);
  ScanPath free_scan(maps, sp.scan_path);
  const auto first = free_scan.next();
  ASSERT_TRUE(first.has_value());

  const HeadKinematics k;
  const PinholeCamera cam = camera320();
  const JointVector q = JointVector::Zero();
  HeadIor ior(k, IorParams{});
  ior.add(pointAlongSight(k, cam, Eye::Left, q, {first->x, first->y}, 1.0),
          std::atan(first->radius / cam.fx), INFINITY, 0);
  ScanPath scan(maps, sp.scan_path);
  ior.inhibit(scan, Eye::Left, q, cam);
  const auto next = scan.next();
  ASSERT_TRUE(next.has_value());
  EXPECT_GT(std::hypot(next->x - first->x, next->y - first->y), first->radius)
      << "the inhibited disc is not attended first";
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
