// SimHead as a HeadBackend: placeAt() puts the head at rest at a pose at once (what a run's start
// pose and the viewer's reset use), and it stays there while time passes.
#include "sim/sim_head.h"

#include <gtest/gtest.h>

#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

TEST(SimHead, PlaceAtPutsTheHeadAtRestThereAtOnce) {
  const std::filesystem::path dir = test::makeTempDir("sim-head-test");
  const std::filesystem::path scene = test::writeSceneWithHead(
      dir, "wall.xml", "<geom name='wall' type='box' pos='3 0 1.2' size='0.05 3 2'/>");
  SimHead head(SimHeadOptions{.scene = scene});
  const JointVector q(0.1, -0.05, 0.04, -0.03);
  head.placeAt(q);
  // One encoder count is 2 pi / 100000 rad.
  const double count = 2 * M_PI / head.encoder().counts_per_revolution;
  HeadState s = head.read();
  EXPECT_LE((s.angles - q).cwiseAbs().maxCoeff(), count);
  EXPECT_EQ(s.velocities.cwiseAbs().maxCoeff(), 0.0);
  head.wait(0.2);
  s = head.read();
  EXPECT_LT((s.angles - q).cwiseAbs().maxCoeff(), 1e-3) << "the targets are at q too";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart
