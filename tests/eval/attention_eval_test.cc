// Table 1 (smart eval table1): the "lands on an object" rule, a rendered single-object scene,
// where the misses land, the JSON schema, determinism of Fig. 11 and bad options.
#include "eval/attention_eval.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "calibration/stereo_calibration.h"
#include "core/error.h"
#include "eval/paper_scenes.h"
#include "saliency/saliency_map_builder.h"
#include "sim/egl_context.h"
#include "sim/ground_truth.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

AttendedRegion regionAt(double x, double y) {
  AttendedRegion r;
  r.x = x;
  r.y = y;
  return r;
}

TEST(RegionsOnObjects, CentrePixelDecidesAndMissingRanksCountAsBackground) {
  cv::Mat seg(40, 60, CV_16UC1, cv::Scalar(0));
  seg(cv::Rect(10, 10, 10, 10)) = 7;  // an object at x, y in [10, 20)
  const std::vector<AttendedRegion> regions = {regionAt(15, 15), regionAt(30, 30),
                                               regionAt(19.4, 12), regionAt(-3, 5)};
  const auto on = regionsOnObjects(seg, regions);
  EXPECT_TRUE(on[0]);
  EXPECT_FALSE(on[1]);  // background
  EXPECT_TRUE(on[2]);   // 19.4 rounds to column 19, inside
  EXPECT_FALSE(on[3]);  // outside the image
  EXPECT_FALSE(on[4]);  // the scan path stopped before rank 5
  // With a tolerance, a centre 3 px beside the object counts; 6 px beside it does not.
  const auto near = regionsOnObjects(seg, {regionAt(22, 15), regionAt(26, 15)}, 4);
  EXPECT_TRUE(near[0]);
  EXPECT_FALSE(near[1]);
  EXPECT_FALSE(regionsOnObjects(seg, {regionAt(22, 15)})[0]);
  EXPECT_THROW(regionsOnObjects(cv::Mat(4, 4, CV_8UC1), regions), SmartError);
}

// A red box at `box_pos` (world, metres) before a plain grey wall 3 m ahead, lit from above.
fs::path singleBoxScene(const fs::path& dir, const std::string& box_pos) {
  return test::writeSceneWithHead(
      dir, "single.xml",
      "<light pos=\"0 0 4\" dir=\"0 0 -1\" diffuse=\"0.8 0.8 0.8\" castshadow=\"false\"/>"
      "<geom name=\"wall\" type=\"box\" pos=\"3 0 1.2\" size=\"0.05 5 3\" rgba=\"0.6 0.6 0.6 1\"/>"
      "<body name=\"box_1\" pos=\"" +
          box_pos +
          "\"><geom type=\"box\" size=\"0.06 0.08 0.08\" rgba=\"0.9 0.15 0.1 1\"/></body>");
}

TEST(RegionsOnObjects, SingleObjectInFrontOfAPlainWallIsRankOneForEveryModel) {
  sharedEglContext();
  const fs::path dir = test::makeTempDir("table1-single");
  const fs::path scene = singleBoxScene(dir, "1.2 0.1 1.25");
  const RenderedView view = renderRestView(scene, 320, 240);
  for (const char* model : {"ico", "icos", "icos-ica"}) {
    SaliencyParams p;
    p.model = parseSaliencyModel(model);
    SaliencyMapBuilder builder(p);
    SaliencyMaps maps;
    builder.compute(view.frame.left.color, maps);
    const auto regions = computeScanPath(maps, kTable1Ranks, p.scan_path);
    ASSERT_FALSE(regions.empty()) << model;
    EXPECT_TRUE(regionsOnObjects(view.frame.left.segmentation, regions)[0]) << model;
    EXPECT_EQ(leftClassAt(view, regions[0].x, regions[0].y), "box") << model;
  }
  fs::remove_all(dir);
}

// Through a camera model and a calibration (here the camera's own truth), a rest view's images
// are rectified as the closed loop sees a calibrated head: the rectified camera, and the rays of
// its pixels (RenderedView::ray) meet what its segmentation shows there.
TEST(RenderedViewTest, ThroughACalibrationTheImagesAreRectifiedAndTheirRaysFollow) {
  sharedEglContext();
  const fs::path dir = test::makeTempDir("rest-view-calibrated");
  const fs::path scene = singleBoxScene(dir, "1.2 0.25 1.3");
  const CameraModelParams typical = cameraPreset("typical");
  const RenderedView raw = renderRestView(scene, 320, 240, typical);
  ASSERT_NE(raw.cameras->truth(), nullptr);
  const StereoCalibration calibration = calibrationOfTruth(*raw.cameras->truth(), 0.12);
  const RenderedView view = renderRestView(scene, 320, 240, typical, &calibration);
  ASSERT_NE(view.rectifier, nullptr);
  EXPECT_EQ(view.frame.left.camera.cx, 160);
  EXPECT_EQ(view.frame.left.camera.fx, view.rectifier->camera().fx);
  EXPECT_GT(cv::norm(view.frame.left.color, raw.frame.left.color, cv::NORM_L1), 0)
      << "the lens's distortion is taken out";
  // The box as the rectified segmentation shows it and as the pixels' rays meet it: the same
  // pixels (the raw lens's rays would put it some pixels aside: principal point, focal length).
  int both = 0, either = 0;
  for (int v = 0; v < 240; v += 2)
    for (int u = 0; u < 320; u += 2) {
      const bool seen = view.frame.left.segmentation.at<uint16_t>(v, u) != 0;
      const AxisHit hit =
          castCameraRay(*view.head, Eye::Left, view.ray(Eye::Left, u + 0.5, v + 0.5));
      const bool met = hit.object != nullptr;
      both += seen && met;
      either += seen || met;
    }
  ASSERT_GT(either, 100) << "the box is in view";
  EXPECT_GT(static_cast<double>(both) / either, 0.99);
  fs::remove_all(dir);
}

TEST(Table1Misses, CountsASecondAreaOnTheSamePillarButNotOneOnAnotherPillar) {
  sharedEglContext();
  const fs::path dir = test::makeTempDir("table1-pillars");
  const fs::path scene = test::writeSceneWithHead(
      dir, "pillars.xml",
      "<light pos=\"0 0 4\" dir=\"0 0 -1\" diffuse=\"0.8 0.8 0.8\" castshadow=\"false\"/>"
      "<geom name=\"back_wall\" type=\"box\" pos=\"6 0 1\" size=\"0.05 8 3\" "
      "rgba=\"0.6 0.6 0.6 1\"/>"
      "<geom name=\"pillar_0\" type=\"box\" pos=\"2 0 1.5\" size=\"0.08 0.08 1.5\" "
      "rgba=\"0.3 0.5 0.3 1\"/>"
      "<geom name=\"pillar_1\" type=\"box\" pos=\"2 -0.6 1.5\" size=\"0.08 0.08 1.5\" "
      "rgba=\"0.5 0.3 0.3 1\"/>");
  const RenderedView view = renderRestView(scene, 320, 240);
  auto surfaceAt = [&](double x, double y) {
    return worldSurfaceOf(*view.head, castPixelRay(*view.head, Eye::Left, 320, 240, x, y));
  };
  // pillar_1's column: past pillar_0 (straight ahead) and the wall between them.
  int right = -1;
  bool left_pillar_0 = false;
  for (int x = 160; x < 320 && right < 0; ++x) {
    const bool pillar = surfaceAt(x, 120) == "pillar";
    if (!pillar) left_pillar_0 = true;
    if (pillar && left_pillar_0) right = x + 2;
  }
  ASSERT_GT(right, 0) << "pillar_1 not in view";
  ASSERT_EQ(surfaceAt(160, 60), "pillar");
  ASSERT_EQ(surfaceAt(30, 120), "wall");
  // Two areas on pillar_0, one on pillar_1, one on the wall, the fifth rank unused.
  const std::vector<AttendedRegion> regions = {regionAt(160, 60), regionAt(right, 120),
                                               regionAt(160, 180), regionAt(30, 120)};
  const std::array<bool, kTable1Ranks> on{};
  Table1Misses misses;
  countTable1Misses(view, regions, on, misses);
  EXPECT_EQ(misses.surface["pillar"], 3);
  EXPECT_EQ(misses.surface["wall"], 1);
  EXPECT_EQ(misses.pillar_again, 1);
  fs::remove_all(dir);
}

TEST(WorldSurfaceOf, NamesTheFloorTheWallAPillarAndTheSky) {
  const fs::path dir = test::makeTempDir("table1-surfaces");
  const fs::path scene = test::writeSceneWithHead(
      dir, "surfaces.xml",
      "<geom name=\"floor\" type=\"plane\" size=\"20 20 0.1\" rgba=\"0.4 0.4 0.4 1\"/>"
      "<geom name=\"back_wall\" type=\"box\" pos=\"6 0 1\" size=\"0.05 8 1\" "
      "rgba=\"0.6 0.6 0.6 1\"/>"
      "<geom name=\"pillar_0\" type=\"box\" pos=\"2 0 1.5\" size=\"0.08 0.08 1.5\" "
      "rgba=\"0.3 0.5 0.3 1\"/>");
  MujocoHead head(scene);
  head.setPose(JointVector::Zero());
  auto at = [&](double x, double y) {
    return worldSurfaceOf(head, castPixelRay(head, Eye::Left, 320, 240, x, y));
  };
  EXPECT_EQ(at(160, 120), "pillar");  // straight ahead
  EXPECT_EQ(at(40, 120), "wall");
  EXPECT_EQ(at(40, 236), "floor");  // looking down, the floor before the wall
  EXPECT_EQ(at(40, 2), "sky");      // above the 2 m wall
  fs::remove_all(dir);
}

TEST(Table1, SmallRunHasTheSchemaCountsWithinBoundsAndARepeatableFigure) {
  const fs::path a = test::makeTempDir("table1-a"), b = test::makeTempDir("table1-b");
  Table1Options o;
  o.images = 3;
  o.seed = 5;
  o.out_dir = a;
  const Table1Result r = evaluateObjectPreference(o);
  const nlohmann::json j = r.json();
  EXPECT_EQ(j["images"], 3);
  EXPECT_EQ(j["settings"]["ior"], "disc");
  EXPECT_EQ(j["settings"]["figure_gate"], false);
  ASSERT_EQ(j["models"].size(), 3u);
  for (const char* model : {"ico", "icos", "icos-ica"}) {
    const auto& m = j["models"][model];
    ASSERT_EQ(m["per_rank"].size(), 5u) << model;
    int total = 0;
    for (int c : m["per_rank"]) {
      EXPECT_GE(c, 0);
      EXPECT_LE(c, 3);
      total += c;
    }
    EXPECT_EQ(m["total"], total);
    EXPECT_NEAR(m["percent"].get<double>(), 100.0 * total / 15, 0.051);
    // Every area off the objects is counted once, on a surface of the busy background.
    int misses = 0;
    for (const auto& [surface, n] : m["misses"]["surface"].items()) {
      EXPECT_TRUE(surface == "wall" || surface == "floor" || surface == "pillar" ||
                  surface == "sky")
          << model << ": " << surface;
      misses += n.get<int>();
    }
    EXPECT_EQ(misses, 15 - total) << model;
    EXPECT_LE(m["misses"]["beside_object"].get<int>(), misses) << model;
    const int on_pillars =
        m["misses"]["surface"].contains("pillar") ? m["misses"]["surface"]["pillar"].get<int>() : 0;
    EXPECT_LE(m["misses"]["pillar_again"].get<int>(), on_pillars) << model;
  }
  ASSERT_EQ(j["single_map"].size(), 4u);
  for (const char* map : {"I", "O", "S", "C"}) {
    const int total = j["single_map"][map]["total"];
    EXPECT_GE(total, 0) << map;
    EXPECT_LE(total, 15) << map;
    EXPECT_NEAR(j["single_map"][map]["percent"].get<double>(), 100.0 * total / 15, 0.051) << map;
  }
  for (const char* f : {"table1.json", "table1.md", "fig11_scan_paths.png"})
    EXPECT_TRUE(fs::exists(a / f)) << f;
  o.out_dir = b;
  const Table1Result again = evaluateObjectPreference(o);
  EXPECT_EQ(again.json(), j);
  EXPECT_EQ(test::readFileBytes(a / "fig11_scan_paths.png"),
            test::readFileBytes(b / "fig11_scan_paths.png"))
      << "same seed, same figure bytes";
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Table1, BadOptionsAreRefusedBeforeAnythingRuns) {
  Table1Options o;
  o.images = 0;
  EXPECT_THROW(evaluateObjectPreference(o), SmartError);
  o.images = 1;
  o.models = {"ico", "itti"};
  try {
    evaluateObjectPreference(o);
    ADD_FAILURE() << "an unknown model was accepted";
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find("itti"), std::string::npos) << e.what();
  }
  o.models = {"ico"};
  o.out_dir = "/proc/smart-cannot-write-here";
  EXPECT_THROW(evaluateObjectPreference(o), SmartError);
}

}  // namespace
}  // namespace smart
