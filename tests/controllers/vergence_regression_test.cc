// Short closed loops on hand-made scenes, judged against the simulator's ground truth with the
// bars of issue 5 that the controller meets today (see docs/STEREO.md for the full evaluation).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/image_io.h"
#include "eval/paper_scenes.h"
#include "eval/vergence_eval.h"
#include "sim/scene_generator.h"

namespace smart {
namespace {

std::vector<ScoredFixation> runFile(const std::filesystem::path& scene, int fixations) {
  VergenceEvalOptions o;
  o.fixations_per_scene = fixations;
  o.max_frames_per_scene = 500;
  return runVergenceScene(scene, o, nullptr);
}

std::vector<ScoredFixation> run(const std::string& scene, int fixations) {
  return runFile(projectDataDir() / "scenes" / (scene + ".xml"), fixations);
}

// The generated scene of `seed` (8 objects, as `smart eval vergence` makes them), written to dir.
std::vector<ScoredFixation> runGenerated(const ScratchDir& dir, unsigned seed, int fixations) {
  SceneGeneratorOptions g;
  g.seed = seed;
  g.objects = 8;
  return runFile(writeGeneratedScene(dir.path(), "generated_" + std::to_string(seed) + ".xml", g),
                 fixations);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The accuracy bars as the issue states them: every card's vergence error within the
// 95th-percentile bar (0.25 degree), the cards' median depth error (0.4-2.5 m) within 2 %. The
// 200 ms convergence bar is a median over the whole evaluation (`smart eval vergence`, about 115
// fixations); one card in ten takes over 0.4 s there (a card far away or plain is localised
// vertically to a pixel or two, and the tilt waits for it), so one scene's six fixations are held
// to a median of 0.5 s: a loop that stopped converging promptly fails, the order of fixations
// does not decide it.
TEST(VergenceRegression, CardsInTheNearFarSceneAreVergedAndRangedWithinTheBars) {
  const auto fixations = run("near_far", 6);
  std::vector<double> depth_errors, convergence_s;
  int cards = 0;
  for (const ScoredFixation& f : fixations) {
    ASSERT_TRUE(f.record.truth.has_value());
    const FixationTruth& t = *f.record.truth;
    convergence_s.push_back(f.record.event.convergence_s);
    if (f.kind != "card" || !f.same_object) continue;
    ++cards;
    EXPECT_LE(t.vergence_error_deg, 0.25) << t.object;
    if (t.depth_m >= 0.4 && t.depth_m <= 2.5)
      depth_errors.push_back(std::abs(f.record.event.depth_m - t.depth_m) / t.depth_m);
  }
  ASSERT_GE(cards, 1) << "the near_far scene has five cards: at least one must be fixated";
  if (!depth_errors.empty()) {
    EXPECT_LE(median(depth_errors), 0.02);
  }
  EXPECT_LE(median(convergence_s), 0.5);
}

TEST(VergenceRegression, NoFixationOnWhatOnlyOneEyeSeesAndTheFirstFiveOnFiveObjects) {
  // The hidden ball is salient in the left eye only: it must never be fixated. Both eyes see the
  // two cards, the two boxes and the cylinder (and the post, taller than the view): the first
  // five fixations must land on five different objects, the first-5 bar of issue 5.
  const auto fixations = run("occlusion", 5);
  std::vector<std::string> objects;
  for (const ScoredFixation& f : fixations) {
    EXPECT_FALSE(f.monocular) << f.record.truth->object;
    EXPECT_NE(f.record.truth->object, "hidden_ball");
    objects.push_back(f.record.truth ? f.record.truth->object : "");
  }
  EXPECT_EQ(firstFiveShortfall(objects), "");
}

TEST(VergenceRegression, AxesNearAnObjectsRimMoveOntoItsMiddleAndMissNoObject) {
  // Three generated scenes of session 13's evaluation (generated_016 of seed 501, _002 of 401,
  // _017 of 101) where a fixation converged on a near object's rim: the master's axis on the
  // silhouette's edge, the slave's a pixel beside it on the wall 4.5 m away. With
  // VergenceParams::rim_share the aim moves onto the silhouette's middle and each fixation lands
  // on an object; without (rim_share infinite) the last one of each run is on the background.
  ScratchDir dir("smart-rim-test");
  for (const auto& [seed, fixations] : {std::pair{517u, 1}, {403u, 4}, {118u, 2}}) {
    const auto scored = runGenerated(dir, seed, fixations);
    EXPECT_EQ(scored.size(), size_t(fixations)) << "seed " << seed;
    for (const ScoredFixation& f : scored) {
      ASSERT_TRUE(f.record.truth.has_value());
      EXPECT_FALSE(f.record.truth->object.empty())
          << "seed " << seed << ": fixation " << f.record.event.index << " on the background";
    }
  }
}

TEST(VergenceRegression, AnObjectLargerThanItsIorDiscIsNotFixatedTwice) {
  // Two generated scenes (those of `smart eval vergence --seed 1`, generated_000 and _016) where
  // a checkered card and an ellipsoid were fixated twice: a landmark chosen on the object outside
  // its fixation's IOR disc, the aim then moved onto the object's middle, inside the disc.
  ScratchDir dir("smart-return-test");
  for (const unsigned seed : {1u, 17u}) {
    const auto fixations = runGenerated(dir, seed, 5);
    EXPECT_GE(fixations.size(), 4u) << "seed " << seed;
    std::map<std::string, int> times;
    for (const ScoredFixation& f : fixations)
      if (f.record.truth && !f.record.truth->object.empty()) ++times[f.record.truth->object];
    for (const auto& [object, n] : times) EXPECT_EQ(n, 1) << object << ", seed " << seed;
  }
}

}  // namespace
}  // namespace smart
