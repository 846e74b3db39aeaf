// The controller paced from outside (smart view): step() repeated is run(), and reset() with
// the head back at rest starts the search over, as on a fresh start.
#include <gtest/gtest.h>

#include <vector>

#include "controllers/vergence_controller.h"
#include "core/image_io.h"
#include "sim/sim_head.h"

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

}  // namespace
}  // namespace smart
