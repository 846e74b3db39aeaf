// Figure and ground before verging: a landmark on the end of a wall (no silhouette that ends
// inside the image) is rejected the frame it is chosen, not after frames of verging on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "controllers/vergence_controller.h"
#include "sim/sim_head.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

class Rejections : public VergenceObserver {
 public:
  void onFixation(const FixationEvent&) override { ++fixations; }
  void onRejection(const RejectionEvent& r) override { reasons.push_back(r.reason); }
  int count(const std::string& reason) const {
    return static_cast<int>(std::count(reasons.begin(), reasons.end(), reason));
  }
  std::vector<std::string> reasons;
  int fixations = 0;
  int abandoned = 0;  // landmarks verged on and then given up (RunSummary::abandoned)
};

// A plain grey wall 2 m ahead that ends 0.3 m left of straight ahead, against the empty black
// beyond: its end is the one salient, well-localised thing in view, and it bounds nothing.
Rejections runOnTheEndOfAWall(bool test_at_choice) {
  const std::string dir = test::makeTempDir("silhouette-test");
  const auto scene = test::writeSceneWithHead(
      dir, "wall_end.xml",
      "<light pos=\"0.5 0 3\" dir=\"0 0 -1\" diffuse=\"0.8 0.8 0.8\"/>"
      "<geom name=\"wall\" type=\"box\" pos=\"2.0 -2.7 1.2\" size=\"0.05 3.0 2.0\" "
      "rgba=\"0.6 0.6 0.62 1\"/>");
  SimHead head(SimHeadOptions{.scene = scene});
  VergenceParams params;
  if (!test_at_choice) params.acceptance.silhouette_at_choice_beyond_m = INFINITY;
  VergenceController controller(head, HeadKinematics(head.mujoco().geometry()), params,
                                SaliencyParams{});
  Rejections seen;
  seen.abandoned = controller.run(1, 120, &seen).abandoned;
  std::filesystem::remove_all(dir);
  return seen;
}

TEST(SilhouetteBeforeVerging, TheEndOfAWallIsRejectedWhenChosen) {
  const Rejections r = runOnTheEndOfAWall(true);
  EXPECT_EQ(r.fixations, 0);
  EXPECT_GT(r.count("no bounded object around the candidate"), 0);
  EXPECT_EQ(r.abandoned, 0) << "no landmark verged on and then given up";
}

// The same run with the test only at fixation: the eyes verge on the wall's end and give up
// (not converged, lost) before the fixation's test is reached.
TEST(SilhouetteBeforeVerging, WithoutItTheEyesSpendFramesOnTheWall) {
  const Rejections r = runOnTheEndOfAWall(false);
  EXPECT_EQ(r.fixations, 0);
  EXPECT_GT(r.abandoned, 0);
}

}  // namespace
}  // namespace smart
