// generateScene: deterministic from the seed, loadable, objects where the issue wants them.
#include "sim/scene_generator.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <fstream>
#include <set>

#include "core/error.h"
#include "core/image_io.h"
#include "sim/mujoco_head.h"
#include "support/run_smart.h"

namespace smart {
namespace {

TEST(SceneGenerator, SameSeedSameTextOtherSeedOtherText) {
  SceneGeneratorOptions o;
  o.seed = 42;
  const std::string a = generateScene(o), b = generateScene(o);
  EXPECT_EQ(a, b);
  o.seed = 43;
  EXPECT_NE(a, generateScene(o));
}

// Writes generateScene(o) to file, the head included; returns file.
std::filesystem::path writeScene(const std::filesystem::path& file, SceneGeneratorOptions o) {
  o.head_include = headIncludePathFor(file, headModelFile());
  std::ofstream(file) << generateScene(o);
  return file;
}

// The one-target scene (Table 2) of `seed`.
SceneGeneratorOptions oneTarget(uint64_t seed) {
  SceneGeneratorOptions o;
  o.seed = seed;
  o.one_target = true;
  return o;
}

TEST(SceneGenerator, WritesLoadableScenesWithObjectsAtTheRequestedDepths) {
  const std::filesystem::path dir = test::makeTempDir("scene-gen");
  std::set<std::string> classes;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    SceneGeneratorOptions o;
    o.seed = seed;
    o.objects = 12;
    MujocoHead head(writeScene(dir / ("s" + std::to_string(seed) + ".xml"), o));
    ASSERT_EQ(head.objects().size(), 12u);
    const Eigen::Vector3d eyes = 0.5 * (head.cameraPose(Eye::Left).translation() +
                                        head.cameraPose(Eye::Right).translation());
    for (const SceneObject& obj : head.objects()) {
      classes.insert(obj.object_class);
      const mjtNum* p = head.data()->xpos + 3 * obj.id;
      const double depth = p[0];
      EXPECT_GE(depth, 0.3 - 1e-6) << obj.name;
      EXPECT_LE(depth, 3.0 + 1e-6) << obj.name;
      // In the field of view: within the generator's azimuth bound as seen from the eyes.
      EXPECT_LT(std::abs(std::atan2(p[1] - eyes.y(), p[0] - eyes.x())), 0.45) << obj.name;
    }
  }
  EXPECT_TRUE(classes.count("card")) << "frontoparallel cards are part of every generator run";
  EXPECT_GE(classes.size(), 5u) << "varied shapes";
  std::filesystem::remove_all(dir);
}

TEST(SceneGenerator, OneTargetSceneHasExactlyOneTargetAmongDistractors) {
  const std::filesystem::path dir = test::makeTempDir("scene-gen-target");
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    MujocoHead head(writeScene(dir / ("t" + std::to_string(seed) + ".xml"), oneTarget(seed)));
    ASSERT_EQ(head.objects().size(), 8u);
    int targets = 0;
    for (const SceneObject& obj : head.objects()) targets += obj.object_class == kTargetClass;
    EXPECT_EQ(targets, 1) << "seed " << seed;
  }
  // Without the option the default scenes are unchanged and never hold the target class.
  SceneGeneratorOptions plain;
  EXPECT_EQ(generateScene(plain).find(std::string("\"") + kTargetClass + "_"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Table 2 counts test images whose first area is the target: an image that does not show it
// would be a miss by construction. Seeds 101, 126 and 166 once put the target outside the left
// eye's field of view (near and to the side: the eye sees it at a larger angle than the head).
TEST(SceneGenerator, OneTargetSceneShowsTheWholeTargetToBothEyesAtRest) {
  const std::filesystem::path dir = test::makeTempDir("scene-gen-visible");
  for (uint64_t seed = 97; seed <= 186; ++seed) {
    MujocoHead head(writeScene(dir / "t.xml", oneTarget(seed)));
    const mjModel* m = head.model();
    const mjData* d = head.data();
    for (const SceneObject& obj : head.objects()) {
      if (obj.object_class != kTargetClass) continue;
      const int g = m->body_geomadr[obj.id];
      const Eigen::Vector3d centre(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1],
                                   d->geom_xpos[3 * g + 2]);
      const Eigen::Matrix3d rot =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * g);
      const Eigen::Vector3d half(m->geom_size[3 * g], m->geom_size[3 * g + 1],
                                 m->geom_size[3 * g + 2]);
      for (Eye eye : {Eye::Left, Eye::Right}) {
        const Eigen::Isometry3d camera_T_world = head.cameraPose(eye).inverse();
        const PinholeCamera camera = head.cameraIntrinsics(eye, 320, 240);
        // Every corner of the ellipsoid's bounding box projects inside the image.
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d corner(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(),
                                       c & 4 ? half.z() : -half.z());
          const Eigen::Vector3d p = camera_T_world * (centre + rot * corner);
          ASSERT_GT(p.z(), 0) << "seed " << seed;
          const Eigen::Vector2d px = camera.project(p);
          EXPECT_TRUE(px.x() >= 0 && px.x() <= 320 && px.y() >= 0 && px.y() <= 240)
              << "seed " << seed << " eye " << static_cast<int>(eye) << ": corner at (" << px.x()
              << ", " << px.y() << ")";
        }
      }
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(SceneGenerator, RejectsImpossibleRequests) {
  SceneGeneratorOptions o;
  o.objects = 0;
  EXPECT_THROW(generateScene(o), SmartError);
  o.objects = 8;
  o.min_depth_m = 3;
  o.max_depth_m = 1;
  EXPECT_THROW(generateScene(o), SmartError);
}

}  // namespace
}  // namespace smart
