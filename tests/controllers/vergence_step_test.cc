// The controller paced from outside (smart view): step() repeated is run(), and reset() with
// the head back at rest starts the search over, as on a fresh start; a stall at home looks aside.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "controllers/vergence_controller.h"
#include "core/image_io.h"
#include "sim/sim_head.h"
#include "sim/simulator_ground_truth.h"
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
  explicit Loop(const VergenceParams& params = {})
      : head(SimHeadOptions{.scene = projectDataDir() / "scenes" / "table_top.xml"}),
        controller(head, HeadKinematics(head.mujoco().geometry()), params, SaliencyParams{}) {}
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

// Frames whose search ran (maps given to the observer) and whether a landmark was being verged on
// after each, with the neck's speed the frame started at.
class SearchLog : public VergenceObserver {
 public:
  void onFrame(const FrameView& v) override {
    searched.push_back(v.maps != nullptr);
    tracking.push_back(v.tracking);
  }
  std::vector<bool> searched, tracking;
};

// With the neck turning fast (as when it recentres the eyes after a fixation), the search waits:
// a landmark chosen then would converge only once the neck has stopped.
TEST(VergenceStep, NoLandmarkIsChosenWhileTheNeckTurnsFast) {
  for (const bool waits : {true, false}) {
    VergenceParams params;
    // The turn below is the test's, not the controller's: it waits for the neck's speed only.
    params.neck.search_max_turn_deg = INFINITY;
    if (!waits) params.neck.search_max_speed_rad_s = INFINITY;
    Loop l(params);
    JointVector turn = JointVector::Zero();
    turn[0] = 0.6;
    l.head.write(turn);
    l.head.wait(0.04);
    SearchLog log;
    std::vector<double> neck_speed;
    for (int k = 0; k < 40 && (log.tracking.empty() || !log.tracking.back()); ++k) {
      neck_speed.push_back(std::abs(l.head.read().velocities[0]));
      l.controller.step(&log);
    }
    const double limit = VergenceParams{}.neck.search_max_speed_rad_s;
    int fast = 0, fast_searched = 0, fast_chosen = 0;
    for (size_t k = 0; k < neck_speed.size(); ++k) {
      if (neck_speed[k] <= limit) continue;
      ++fast;
      fast_searched += log.searched[k];
      fast_chosen += log.tracking[k];
    }
    if (waits) {
      EXPECT_GE(fast, 3) << "the neck turned faster than " << limit << " rad/s for a few frames";
      EXPECT_EQ(fast_searched, 0);
      EXPECT_EQ(fast_chosen, 0);
      ASSERT_FALSE(log.tracking.empty());
      EXPECT_TRUE(log.tracking.back()) << "a landmark is chosen once the neck has slowed";
    } else {
      EXPECT_GT(fast_searched, 0) << "without the wait the search runs during the turn";
    }
  }
}

// Nothing to fixate: a plain grey wall 3 m ahead, filling the view.
std::filesystem::path writePlainWallScene(const std::filesystem::path& dir) {
  return test::writeSceneWithHead(
      dir, "plain_wall.xml",
      "<geom name='wall' type='box' pos='3 0 1.2' size='0.05 6 3' rgba='0.7 0.72 0.75 1'/>");
}

// A head whose neck does not turn (a jammed joint, a dead motor): the neck keeps its angle
// whatever is commanded; the rest is the simulated head's.
class StuckNeckHead : public HeadBackend {
 public:
  explicit StuckNeckHead(SimHead& head) : head_(head), neck_(head.read().angles[0]) {}
  std::string name() const override { return "stuck-neck"; }
  HeadState read() override { return head_.read(); }
  void write(const JointVector& targets) override {
    JointVector t = targets;
    t[0] = neck_;
    head_.write(t);
  }
  void grab(StereoFrame& frame) override { head_.grab(frame); }
  void wait(double seconds) override { head_.wait(seconds); }
  void stop() override { head_.stop(); }
  void placeAt(const JointVector& q) override { head_.placeAt(q); }
  JointLimits limits() const override { return head_.limits(); }
  EncoderCalibration encoder() const override { return head_.encoder(); }
  double baseline() const override { return head_.baseline(); }

 private:
  SimHead& head_;
  double neck_;
};

// A plain wall: the search stalls and the head is told to look aside; with a neck that cannot
// turn, the search waits for it only search_max_wait_frames frames, then goes on.
TEST(VergenceStep, ANeckThatCannotTurnDelaysTheSearchOnlyABoundedTime) {
  const std::filesystem::path dir = test::makeTempDir("vergence-stuck-neck-test");
  const std::filesystem::path scene = writePlainWallScene(dir);
  SimHead sim(SimHeadOptions{.scene = scene});
  StuckNeckHead head(sim);
  VergenceParams params;
  VergenceController controller(head, HeadKinematics(sim.mujoco().geometry()), params,
                                SaliencyParams{});
  SearchLog log;
  for (int k = 0; k < params.neck.stalled_frames + params.neck.search_max_wait_frames + 10; ++k)
    controller.step(&log);
  EXPECT_NEAR(sim.read().angles[0], 0.0, 1e-3) << "the neck did not turn";
  // The longest run of frames without a search.
  int longest = 0, run = 0;
  for (const bool searched : log.searched) {
    run = searched ? 0 : run + 1;
    longest = std::max(longest, run);
  }
  EXPECT_EQ(longest, params.neck.search_max_wait_frames);
  EXPECT_TRUE(log.searched.back()) << "the search goes on";
  std::filesystem::remove_all(dir);
}

// Nothing to fixate: a plain wall. The run starts at home, so the first stall's turn (home)
// would repeat the search that stalled; the head looks aside instead (stall_pans_deg[1]).
TEST(VergenceStep, AStallAtHomeLooksAsideFirst) {
  const std::filesystem::path dir = test::makeTempDir("vergence-stall-test");
  const std::filesystem::path scene = writePlainWallScene(dir);
  SimHead head(SimHeadOptions{.scene = scene});
  VergenceParams params;
  ASSERT_GE(params.neck.stall_pans_deg.size(), 2u);
  ASSERT_EQ(params.neck.stall_pans_deg[0], 0.0) << "the first stall turns home";
  VergenceController controller(head, HeadKinematics(head.mujoco().geometry()), params,
                                SaliencyParams{});
  const RunSummary ran = controller.run(1, params.neck.stalled_frames + 20);
  EXPECT_EQ(ran.fixations, 0);
  const double pan_deg = head.read().angles[0] * 180 / M_PI;
  EXPECT_GT(pan_deg * params.neck.stall_pans_deg[1], 0) << "neck pan " << pan_deg << " deg";
  EXPECT_GT(std::abs(pan_deg), 2.0) << "the neck turns towards " << params.neck.stall_pans_deg[1];
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart

namespace smart {
namespace {

// Through cameras two frames late (and nothing else of a camera model), the loop still fixates,
// and each fixation's depth is the ground truth's: its late images are paired with the angles
// they were exposed at.
TEST(VergenceStep, ImagesTwoFramesLateStillGiveTrueDepths) {
  CameraModelParams late;
  late.preset = "late";
  late.latency_frames = 2;
  SimHead head(
      SimHeadOptions{.scene = projectDataDir() / "scenes" / "table_top.xml", .camera = late});
  SimulatorGroundTruth truth(head.mujoco(), head.cameras());
  VergenceController controller(head, HeadKinematics(head.mujoco().geometry()), VergenceParams{},
                                SaliencyParams{});
  struct Check : VergenceObserver {
    explicit Check(const GroundTruth& t) : truth(t) {}
    void onFixation(const FixationEvent& f) override {
      depths.push_back({f.depth_m, truth.fixation().depth_m});
    }
    const GroundTruth& truth;
    std::vector<std::pair<double, double>> depths;
  } check(truth);
  controller.run(3, 240, &check);
  ASSERT_GE(check.depths.size(), 3u);
  for (const auto& [estimated, true_depth] : check.depths)
    EXPECT_NEAR(estimated / true_depth, 1.0, 0.1) << estimated << " m vs " << true_depth << " m";
}

}  // namespace
}  // namespace smart
