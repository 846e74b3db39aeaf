// Fig. 14 (smart eval popout): Spearman's rank correlation on known inputs, the nearest visible
// object by ground truth, and bad options.
#include "eval/popout_eval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "sim/egl_context.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

TEST(SpearmanRankCorrelation, KnownValues) {
  EXPECT_DOUBLE_EQ(spearmanRankCorrelation({1, 2, 3, 4}, {0.5, 0.9, 2.0, 7.0}), 1.0);
  EXPECT_DOUBLE_EQ(spearmanRankCorrelation({1, 2, 3, 4}, {3.0, 2.0, 1.5, 0.4}), -1.0);
  // Ranks (1,2,3,4,5) vs (2,1,4,3,5): 1 - 6*4/(5*24) = 0.8 (no ties).
  EXPECT_NEAR(spearmanRankCorrelation({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8, 1e-12);
  // Ties get their mean rank: (1,2,3) vs (1,1,2) -> ranks (1.5,1.5,3), Pearson = sqrt(3)/2.
  EXPECT_NEAR(spearmanRankCorrelation({1, 2, 3}, {1, 1, 2}), std::sqrt(3.0) / 2, 1e-12);
  EXPECT_TRUE(std::isnan(spearmanRankCorrelation({1, 2, 3}, {2, 2, 2})));
  EXPECT_THROW(spearmanRankCorrelation({1, 2}, {1, 2, 3}), SmartError);
  EXPECT_THROW(spearmanRankCorrelation({1}, {1}), SmartError);
}

TEST(NearestVisibleObject, PicksTheNearerOfTwoObjectsBothEyesSee) {
  sharedEglContext();
  const fs::path dir = test::makeTempDir("popout-nearest");
  const fs::path scene = test::writeSceneWithHead(
      dir, "two.xml",
      "<light pos=\"0 0 4\" dir=\"0 0 -1\" diffuse=\"0.8 0.8 0.8\" castshadow=\"false\"/>"
      "<body name=\"ball_far\" pos=\"2.0 -0.2 1.2\"><geom type=\"sphere\" size=\"0.15\" rgba=\"0.2 "
      "0.4 0.9 1\"/></body>"
      "<body name=\"ball_near\" pos=\"1.0 0.15 1.2\"><geom type=\"sphere\" size=\"0.05\" "
      "rgba=\"0.9 0.4 0.2 1\"/></body>");
  const RenderedView view = renderRestView(scene, 320, 240);
  EXPECT_EQ(nearestVisibleObject(view), "ball_near");
  EXPECT_EQ(visibleObjectsByDepth(view), (std::vector<std::string>{"ball_near", "ball_far"}));
  // An object too small to be seen (fewer pixels than asked for) is not a candidate.
  EXPECT_EQ(nearestVisibleObject(view, 100000), "");
  fs::remove_all(dir);
}

TEST(Popout, BadOptionsAreRefused) {
  PopoutOptions o;
  o.scenes = 0;
  EXPECT_THROW(evaluatePopout(o), SmartError);
  o.scenes = 1;
  o.tau_m = 0;
  EXPECT_THROW(evaluatePopout(o), SmartError);
  o.tau_m = 1.5;
  o.fixations = 0;
  EXPECT_THROW(evaluatePopout(o), SmartError);
}

}  // namespace
}  // namespace smart
