// Preference and refusal on rendered scenes (issue 4, Figs. 12-13): after training on some
// scenes to refuse one class and prefer another, the scan paths of other scenes change: the
// refused class leaves the first three regions and the preferred class becomes region 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "attention/preference_modulator.h"
#include "attention/scan_path_training.h"
#include "saliency/saliency_map_builder.h"
#include "sim/egl_context.h"
#include "sim/ground_truth.h"
#include "sim/mujoco_head.h"
#include "sim/stereo_renderer.h"
#include "support/run_smart.h"
#include "support/scene_files.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

constexpr int kTrainScenes = 6, kTestScenes = 10, kTrainRegions = 6, kTestRegions = 3;
const char* const kClasses[] = {"ball", "mug", "card", "box"};

// One object of each class, each class of one look, at random places and depths (1.0-1.6 m,
// each about 7 degrees across): like the paper's test images of the same kinds of things.
fs::path writeScene(const fs::path& dir, int seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<std::pair<double, double>> slots;  // (azimuth, elevation), rad, far enough apart
  for (double az : {-0.3, -0.1, 0.1, 0.3})
    for (double el : {-0.12, 0.12}) slots.push_back({az, el});
  std::shuffle(slots.begin(), slots.end(), rng);
  std::ostringstream body;
  body << "<light pos=\"0.5 0 3\" dir=\"0 0 -1\" diffuse=\"0.8 0.8 0.8\" castshadow=\"false\"/>\n"
       << "<geom name=\"floor\" type=\"plane\" size=\"6 6 0.1\" rgba=\"0.42 0.40 0.38 1\"/>\n"
       << "<geom name=\"wall\" type=\"box\" pos=\"3 0 1.5\" size=\"0.05 4 1.5\" rgba=\"0.66 0.66 "
          "0.62 1\"/>\n";
  for (int k = 0; k < 4; ++k) {
    const auto [az, el] = slots[k];
    const double depth = 1.0 + 0.6 * unit(rng);
    const double r = depth * 0.06 * (0.9 + 0.2 * unit(rng));
    const double x = depth, y = depth * std::tan(az), z = 1.2 + depth * std::tan(el);
    body << "<body name=\"" << kClasses[k] << "_1\" pos=\"" << x << " " << y << " " << z
         << "\" euler=\"0 0 " << std::atan2(y, x - 0.03) << "\">";
    switch (k) {
      case 0:
        body << "<geom type=\"sphere\" size=\"" << r << "\" rgba=\"1 0.55 0.05 1\"/>";
        break;
      case 1:
        body << "<geom type=\"cylinder\" size=\"" << 0.8 * r << " " << r
             << "\" rgba=\"0.85 0.1 0.1 1\"/>";
        break;
      case 2:
        body << "<geom type=\"box\" size=\"0.003 " << r << " " << 0.75 * r
             << "\" material=\"card_mat\"/>";
        break;
      case 3:
        body << "<geom type=\"box\" size=\"" << 0.7 * r << " " << 0.7 * r << " " << 0.7 * r
             << "\" rgba=\"0.45 0.2 0.75 1\"/>";
        break;
    }
    body << "</body>\n";
  }
  const std::string assets =
      "<texture name=\"card_tex\" type=\"cube\" builtin=\"flat\" rgb1=\"0.95 0.95 0.9\" "
      "width=\"64\" "
      "height=\"64\" mark=\"random\" random=\"0.35\" markrgb=\"0.1 0.2 0.6\"/>"
      "<material name=\"card_mat\" texture=\"card_tex\"/>";
  return test::writeSceneWithHead(dir, "scene_" + std::to_string(seed) + ".xml", body.str(),
                                  assets);
}

struct RenderedScene {
  std::unique_ptr<MujocoHead> head;
  StereoFrame frame;
  SaliencyMaps maps;
};

class PreferenceSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    sharedEglContext();
    dir_ = test::makeTempDir("preference_scene");
    SaliencyMapBuilder builder(params_);
    for (int s = 0; s < kTrainScenes + kTestScenes; ++s) {
      RenderedScene& scene = scenes_.emplace_back();
      scene.head = std::make_unique<MujocoHead>(writeScene(dir_, 100 + s));
      StereoRenderer renderer(*scene.head, 320, 240);
      renderer.render(scene.frame, kRenderColor | kRenderSegmentation);
      scene.frame.left.color = scene.frame.left.color.clone();  // maps keep a header of it
      builder.compute(scene.frame.left.color, scene.maps);
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Classes of the first count regions of scene s's scan path (with the modulator, if any).
  std::vector<std::string> scanClasses(int s, int count, RegionModulator* modulator) {
    std::vector<std::string> classes;
    for (const AttendedRegion& r :
         computeScanPath(scenes_[s].maps, count, params_.scan_path, modulator))
      classes.push_back(objectClassAt(scenes_[s].frame.left, *scenes_[s].head, r.x, r.y));
    return classes;
  }

  SaliencyParams params_;
  fs::path dir_;
  std::vector<RenderedScene> scenes_;
};

TEST_F(PreferenceSceneTest, RefusedClassLeavesTopThreePreferredBecomesFirst) {
  // The classes come from the bottom-up scan paths of the training scenes, not from the answer:
  // refuse the class seen most in the first three regions, prefer the class most often second
  // (of the others), so that before training it is attended, but seldom first.
  std::map<std::string, int> in_top3, second;
  for (int s = 0; s < kTrainScenes; ++s) {
    const auto classes = scanClasses(s, kTestRegions, nullptr);
    for (size_t k = 0; k < classes.size(); ++k) in_top3[classes[k]] += 1;
    if (classes.size() >= 2) second[classes[1]] += 1;
  }
  std::string refuse, prefer;
  for (const char* c : kClasses)
    if (refuse.empty() || in_top3[c] > in_top3[refuse]) refuse = c;
  for (const char* c : kClasses)
    if (c != refuse && (prefer.empty() || second[c] > second[prefer])) prefer = c;

  PreferenceMemory memory(saliencyFeatureLayout());
  const ClassSupervisor supervisor({prefer}, {refuse});
  for (int s = 0; s < kTrainScenes; ++s) {
    const auto supervise = [&](const AttendedRegion& r, const FeaturePatch&) {
      return supervisor.decide(objectClassAt(scenes_[s].frame.left, *scenes_[s].head, r.x, r.y));
    };
    trainOnScanPath(scenes_[s].maps, params_.scan_path, kTrainRegions, supervise, memory);
  }
  ASSERT_GT(memory.preferred().categoryCount(), 0);
  ASSERT_GT(memory.refused().categoryCount(), 0);

  PreferenceModulator modulator(memory);
  int refused_before = 0, refused_after = 0, first_before = 0, first_after = 0, became_first = 0;
  for (int s = kTrainScenes; s < kTrainScenes + kTestScenes; ++s) {
    const auto before = scanClasses(s, kTestRegions, nullptr);
    const auto after = scanClasses(s, kTestRegions, &modulator);
    refused_before += std::count(before.begin(), before.end(), refuse) > 0;
    refused_after += std::count(after.begin(), after.end(), refuse) > 0;
    const bool was_first = !before.empty() && before[0] == prefer;
    const bool is_first = !after.empty() && after[0] == prefer;
    first_before += was_first;
    first_after += is_first;
    became_first += !was_first && is_first;
    std::string b, a;
    for (const auto& c : before) b += " " + (c.empty() ? "-" : c);
    for (const auto& c : after) a += " " + (c.empty() ? "-" : c);
    std::cout << "test scene " << s << ": before [" << b << " ] after [" << a << " ]\n";
  }
  std::cout << "refuse " << refuse << ", prefer " << prefer << ": refused in the first three "
            << refused_before << " -> " << refused_after << " of " << kTestScenes
            << " images; preferred first " << first_before << " -> " << first_after << "\n";
  EXPECT_GT(refused_before, kTestScenes / 2) << "the refused class must be in the top 3 before";
  EXPECT_EQ(refused_after, 0);
  EXPECT_GT(first_after, kTestScenes / 2) << "preferred must be region 1 in most test images";
  EXPECT_GE(2 * became_first, kTestScenes - first_before)
      << "most images where the preferred class was not first must now have it first";
}

}  // namespace
}  // namespace smart
