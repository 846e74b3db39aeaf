// Short closed loops on hand-made scenes, judged against the simulator's ground truth with the
// bars of issue 5 that the controller meets today (see docs/STEREO.md for the full evaluation).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/image_io.h"
#include "eval/paper_scenes.h"
#include "eval/vergence_eval.h"
#include "sim/scene_generator.h"

namespace smart {
namespace {

std::vector<ScoredFixation> run(const std::string& scene, int fixations) {
  VergenceEvalOptions o;
  o.fixations_per_scene = fixations;
  o.max_frames_per_scene = 500;
  return runVergenceScene(projectDataDir() / "scenes" / (scene + ".xml"), o, nullptr);
}

TEST(VergenceRegression, CardsInTheNearFarSceneAreVergedAndRangedWithinTheBars) {
  const auto fixations = run("near_far", 6);
  int cards = 0;
  for (const ScoredFixation& f : fixations) {
    ASSERT_TRUE(f.record.truth.has_value());
    const FixationTruth& t = *f.record.truth;
    if (f.kind != "card" || !f.same_object) continue;
    ++cards;
    EXPECT_LE(t.vergence_error_deg, 0.25) << t.object;
    if (t.depth_m >= 0.4 && t.depth_m <= 2.5) {
      EXPECT_LE(std::abs(f.record.event.depth_m - t.depth_m) / t.depth_m, 0.02) << t.object;
    }
    EXPECT_LE(f.record.event.convergence_s, 0.4) << t.object;
  }
  EXPECT_GE(cards, 1) << "the near_far scene has five cards: at least one must be fixated";
}

TEST(VergenceRegression, NoFixationOnWhatOnlyOneEyeSees) {
  // The hidden ball is salient in the left eye only: it must never be fixated; what both eyes
  // see (the post, the cards, the box) may be.
  const auto fixations = run("occlusion", 3);
  EXPECT_GE(fixations.size(), 1u) << "nothing fixated in 500 frames";
  for (const ScoredFixation& f : fixations) {
    EXPECT_FALSE(f.monocular) << f.record.truth->object;
    EXPECT_NE(f.record.truth->object, "hidden_ball");
  }
}

TEST(VergenceRegression, AnObjectLargerThanItsIorDiscIsNotFixatedTwice) {
  // Two generated scenes (those of `smart eval vergence --seed 1`, generated_000 and _016) where
  // a checkered card and an ellipsoid were fixated twice: a landmark chosen on the object outside
  // its fixation's IOR disc, the aim then moved onto the object's middle, inside the disc.
  ScratchDir dir("smart-return-test");
  for (const unsigned seed : {1u, 17u}) {
    SceneGeneratorOptions g;
    g.seed = seed;
    g.objects = 8;
    VergenceEvalOptions o;
    o.fixations_per_scene = 5;
    o.max_frames_per_scene = 500;
    const auto fixations = runVergenceScene(
        writeGeneratedScene(dir.path(), "generated_" + std::to_string(seed) + ".xml", g), o,
        nullptr);
    EXPECT_GE(fixations.size(), 4u) << "seed " << seed;
    std::map<std::string, int> times;
    for (const ScoredFixation& f : fixations)
      if (f.record.truth && !f.record.truth->object.empty()) ++times[f.record.truth->object];
    for (const auto& [object, n] : times) EXPECT_EQ(n, 1) << object << ", seed " << seed;
  }
}

TEST(VergenceRegression, SameSceneSameFixations) {
  const auto a = run("near_far", 2), b = run("near_far", 2);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].record.event.depth_m, b[i].record.event.depth_m);
    EXPECT_EQ(a[i].record.event.frames, b[i].record.event.frames);
  }
}

}  // namespace
}  // namespace smart
