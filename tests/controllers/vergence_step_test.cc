// The controller paced from outside (smart view): step() repeated is run(), and reset() with
// the head back at rest starts the search over, as on a fresh start; a stall at home looks aside.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "controllers/vergence_controller.h"
#include "core/image_io.h"
#include "sim/sim_head.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

class FixationList : public VergenceObserver {
 public:
  void onFixation(const FixationEvent& f) override { fixations.push_back(f); }
  std::vector<FixationEvent> fixations;
};

struct Loop {
  Loop()
      : head(SimHeadOptions{.scene = projectDataDir() / "scenes" / "table_top.xml"}),
        controller(head, HeadKinematics(head.mujoco().geometry()), VergenceParams{},
                   SaliencyParams{}) {}
  SimHead head;
  VergenceController controller;
  FixationList seen;
};

TEST(VergenceStep, StepRepeatedIsRun) {
  Loop a, b;
  const RunSummary ran = a.controller.run(1, 60, &a.seen);
  while (b.seen.fixations.empty() && b.controller.summary().frames < 60) b.controller.step(&b.seen);
  ASSERT_EQ(a.seen.fixations.size(), 1u) << "table_top: a fixation within 60 frames";
  ASSERT_EQ(b.seen.fixations.size(), 1u);
  EXPECT_EQ(ran.frames, b.controller.summary().frames);
  EXPECT_EQ(a.seen.fixations[0].depth_m, b.seen.fixations[0].depth_m);
  EXPECT_EQ(a.seen.fixations[0].frames, b.seen.fixations[0].frames);
}

TEST(VergenceStep, ResetAtRestStartsTheSearchOver) {
  Loop l;
  l.controller.run(2, 200, &l.seen);
  ASSERT_EQ(l.seen.fixations.size(), 2u);
  const FixationEvent first = l.seen.fixations[0];
  EXPECT_NE(l.seen.fixations[1].depth_m, first.depth_m) << "IOR: the second is elsewhere";

  l.head.setPose(JointVector::Zero());
  l.controller.reset();
  l.controller.run(1, 200, &l.seen);
  ASSERT_EQ(l.seen.fixations.size(), 3u);
  const FixationEvent& again = l.seen.fixations[2];
  EXPECT_EQ(again.index, 2) << "counts go on";
  EXPECT_NEAR(again.depth_m, first.depth_m, 1e-6) << "the first landmark again: IOR forgotten";
  EXPECT_EQ(again.frames, first.frames);
}

// Nothing to fixate: a plain wall. The run starts at home, so the first stall's turn (home)
// would repeat the search that stalled; the head looks aside instead (stall_pans_deg[1]).
TEST(VergenceStep, AStallAtHomeLooksAsideFirst) {
  const std::filesystem::path dir = test::makeTempDir("vergence-stall-test");
  const std::filesystem::path scene = test::writeSceneWithHead(
      dir, "plain_wall.xml",
      "<geom name='wall' type='box' pos='3 0 1.2' size='0.05 6 3' rgba='0.7 0.72 0.75 1'/>");
  SimHead head(SimHeadOptions{.scene = scene});
  VergenceParams params;
  ASSERT_GE(params.stall_pans_deg.size(), 2u);
  ASSERT_EQ(params.stall_pans_deg[0], 0.0) << "the first stall turns home";
  VergenceController controller(head, HeadKinematics(head.mujoco().geometry()), params,
                                SaliencyParams{});
  const RunSummary ran = controller.run(1, params.stalled_frames + 20);
  EXPECT_EQ(ran.fixations, 0);
  const double pan_deg = head.read().angles[0] * 180 / M_PI;
  EXPECT_GT(pan_deg * params.stall_pans_deg[1], 0) << "neck pan " << pan_deg << " deg";
  EXPECT_GT(std::abs(pan_deg), 2.0) << "the neck turns towards " << params.stall_pans_deg[1];
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart
