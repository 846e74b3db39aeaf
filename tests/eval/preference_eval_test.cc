// Table 2 (smart eval table2): the simulated trainer, hit counting on a rendered target, the JSON
// schema of a small run and bad options.
#include "eval/preference_eval.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "sim/egl_context.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

TEST(PreferenceEval, TrainerPrefersTheTargetAndRefusesEverythingElse) {
  EXPECT_EQ(superviseTarget(kTargetClass), Supervision::Prefer);
  EXPECT_EQ(superviseTarget("ball"), Supervision::Refuse);
  EXPECT_EQ(superviseTarget(""), Supervision::Refuse);  // floor, wall, sky
}

TEST(PreferenceEval, FirstAreaCountsAsAHitOnlyOnTheTarget) {
  sharedEglContext();
  const fs::path dir = test::makeTempDir("table2-hit");
  // The target straight ahead (image centre), a ball to the left.
  const fs::path scene = test::writeSceneWithHead(
      dir, "target.xml",
      "<light pos=\"0 0 4\" dir=\"0 0 -1\" diffuse=\"0.8 0.8 0.8\" castshadow=\"false\"/>"
      "<body name=\"lips_1\" pos=\"1.5 0 1.2\"><geom type=\"ellipsoid\" size=\"0.03 0.1 0.04\" "
      "rgba=\"0.8 0.2 0.25 1\"/></body>"
      "<body name=\"ball_2\" pos=\"1.5 0.4 1.2\"><geom type=\"sphere\" size=\"0.06\" "
      "rgba=\"0.2 0.4 0.9 1\"/></body>");
  const RenderedView view = renderRestView(scene, 320, 240);
  AttendedRegion centre, left, sky;
  centre.x = 159.5, centre.y = 119.5;
  sky.x = 160, sky.y = 5;
  // The ball's pixel: the left image column where its segmentation is.
  const SceneObject* ball = nullptr;
  for (const SceneObject& o : view.head->objects())
    if (o.name == "ball_2") ball = &o;
  ASSERT_NE(ball, nullptr);
  cv::Mat mask = view.frame.left.segmentation == ball->id;
  const cv::Moments mo = cv::moments(mask, true);
  ASSERT_GT(mo.m00, 0);
  left.x = mo.m10 / mo.m00, left.y = mo.m01 / mo.m00;
  EXPECT_TRUE(firstAreaOnTarget(view, {centre, left}));
  EXPECT_FALSE(firstAreaOnTarget(view, {left, centre}));
  EXPECT_FALSE(firstAreaOnTarget(view, {sky}));
  EXPECT_FALSE(firstAreaOnTarget(view, {}));
  // Beside the target: 3 px left of its leftmost pixel on the centre row is near (within 4 px,
  // one SM pixel) but not on it; 6 px left is neither.
  const SceneObject* lips = nullptr;
  for (const SceneObject& o : view.head->objects())
    if (o.name == "lips_1") lips = &o;
  ASSERT_NE(lips, nullptr);
  EXPECT_EQ(targetPixels(view), cv::countNonZero(view.frame.left.segmentation == lips->id));
  EXPECT_GE(targetPixels(view), 16);
  const cv::Mat row = view.frame.left.segmentation.row(120) == lips->id;
  std::vector<cv::Point> on_row;
  cv::findNonZero(row, on_row);
  ASSERT_FALSE(on_row.empty());
  const int leftmost =
      std::min_element(on_row.begin(), on_row.end(), [](auto a, auto b) { return a.x < b.x; })->x;
  AttendedRegion beside, apart;
  beside.x = leftmost - 3, beside.y = 120;
  apart.x = leftmost - 6, apart.y = 120;
  EXPECT_FALSE(firstAreaOnTarget(view, {beside}));
  EXPECT_TRUE(firstAreaNearTarget(view, {beside}));
  EXPECT_FALSE(firstAreaNearTarget(view, {apart}));
  EXPECT_TRUE(firstAreaNearTarget(view, {centre}));
  EXPECT_FALSE(firstAreaNearTarget(view, {}));
  fs::remove_all(dir);
}

TEST(Table2, SmallRunHasTheSchemaAndCountsWithinBounds) {
  const fs::path out = test::makeTempDir("table2-run");
  Table2Options o;
  o.train = 3;
  o.test = 4;
  o.out_dir = out;
  const Table2Result r = evaluatePreference(o);
  const nlohmann::json j = r.json();
  EXPECT_EQ(j["train"], 3);
  EXPECT_EQ(j["test"], 4);
  EXPECT_GE(j["test_target_visible"].get<int>(), 0);
  EXPECT_LE(j["test_target_visible"].get<int>(), 4);
  EXPECT_GE(j["top_down_target_within_4px"]["hits"].get<int>(), j["top_down"]["hits"].get<int>())
      << "on the target is also within 4 px of it";
  for (const char* k : {"bottom_up", "top_down", "top_down_target_within_4px"}) {
    const int hits = j[k]["hits"];
    EXPECT_GE(hits, 0);
    EXPECT_LE(hits, 4);
    EXPECT_NEAR(j[k]["percent"].get<double>(), 25.0 * hits, 0.051);
  }
  EXPECT_GT(r.preferred_categories + r.refused_categories, 0) << "training learned something";
  for (const char* f :
       {"table2.json", "table2.md", "fig12_training.png", "fig13_preferred_target.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const fs::path again = test::makeTempDir("table2-again");
  o.out_dir = again;
  EXPECT_EQ(evaluatePreference(o).json(), j);
  for (const char* f : {"fig12_training.png", "fig13_preferred_target.png"})
    EXPECT_EQ(test::readFileBytes(out / f), test::readFileBytes(again / f))
        << f << ": same seed, same bytes";
  fs::remove_all(out);
  fs::remove_all(again);
}

TEST(Table2, BadOptionsAreRefused) {
  Table2Options o;
  o.train = 0;
  EXPECT_THROW(evaluatePreference(o), SmartError);
  o.train = 2;
  o.test = 0;
  EXPECT_THROW(evaluatePreference(o), SmartError);
  o.test = 2;
  o.model = "nope";
  EXPECT_THROW(evaluatePreference(o), SmartError);
  o.model = "icos-ica";
  o.preference_margin = 1.0;
  EXPECT_THROW(evaluatePreference(o), SmartError);
  o.preference_margin = 0.15;
  o.modulation_candidates = -1;
  EXPECT_THROW(evaluatePreference(o), SmartError);
}

}  // namespace
}  // namespace smart
