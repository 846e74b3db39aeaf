// Scoring of the vergence evaluation on hand-built fixation lists: the first-5 row and its
// per-scene reasons, and the per-scene table of results.md.
#include <gtest/gtest.h>

#include "eval/vergence_eval.h"

namespace smart {
namespace {

ScoredFixation fixation(const std::string& scene, const std::string& object, bool same = true) {
  ScoredFixation f;
  f.scene = scene;
  FixationTruth t;
  t.object = object;
  f.record.truth = t;
  f.record.right_object = same ? object : "other";
  f.same_object = same;
  f.kind = "other";
  return f;
}

TEST(FirstFiveShortfall, FiveDifferentObjectsPass) {
  EXPECT_EQ(firstFiveShortfall({"a", "b", "c", "d", "e"}), "");
  EXPECT_EQ(firstFiveShortfall({"a", "b", "c", "d", "e", "a"}), "") << "only the first five count";
}

TEST(FirstFiveShortfall, SaysWhyNot) {
  EXPECT_EQ(firstFiveShortfall({"a", "b", "", "d", "e"}), "fixation 3 on the background");
  EXPECT_EQ(firstFiveShortfall({"a", "b", "c", "b", "e"}), "fixation 4 returns to b");
  EXPECT_EQ(firstFiveShortfall({"a", "b", "c"}), "3 fixations in the frame budget");
  EXPECT_EQ(firstFiveShortfall({}), "0 fixations in the frame budget");
  // The background outranks a repeat, a repeat a short list.
  EXPECT_EQ(firstFiveShortfall({"a", "a", ""}), "fixation 3 on the background");
  EXPECT_EQ(firstFiveShortfall({"a", "a"}), "fixation 2 returns to a");
}

TEST(SceneOutcomes, ListEverySceneInOrderWithItsFixations) {
  const std::vector<ScoredFixation> all = {fixation("s1", "a"),        fixation("s2", "x"),
                                           fixation("s1", "b", false), fixation("s1", "c"),
                                           fixation("s1", "d"),        fixation("s1", "e")};
  const auto outcomes = sceneOutcomes({"s1", "s2", "s3"}, all);
  ASSERT_EQ(outcomes.size(), 3u);
  EXPECT_EQ(outcomes[0].objects, (std::vector<std::string>{"a", "b", "c", "d", "e"}));
  EXPECT_EQ(outcomes[0].same_object, (std::vector<bool>{true, false, true, true, true}));
  EXPECT_EQ(outcomes[0].first5_shortfall, "");
  EXPECT_EQ(outcomes[1].first5_shortfall, "1 fixation in the frame budget");
  EXPECT_TRUE(outcomes[2].objects.empty()) << "a scene without fixations is listed too";

  const VergenceMetrics m = scoreFixations(all, 3);
  EXPECT_DOUBLE_EQ(m.first5_distinct_share, 1.0 / 3);
  EXPECT_EQ(m.scenes_short_of_5, 2);
}

TEST(VergenceMarkdown, HasAPerSceneTableWithTheReasons) {
  VergenceEvalResult r;
  r.fixations = {fixation("near", "a"), fixation("near", "", false), fixation("near", "b", false)};
  r.scenes = sceneOutcomes({"near", "empty"}, r.fixations);
  r.metrics = scoreFixations(r.fixations, 2);
  const std::string md = r.markdown();
  EXPECT_NE(md.find("| near | a, -*, b* | **no**: fixation 2 on the background |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| empty | none | **no**: 0 fixations in the frame budget |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace smart
