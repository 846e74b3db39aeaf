// ICA: FastICA separates mixed independent sources; the filter file round-trips and every kind
// of bad file is refused with a message naming the problem; training gives usable filters.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/error.h"
#include "saliency/fast_ica.h"
#include "saliency/ica_filters.h"
#include "saliency/ica_integration.h"
#include "saliency/ica_training.h"
#include "saliency/saliency_map_builder.h"
#include "saliency/synthetic_images.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

TEST(FastIca, SeparatesTwoMixedNonGaussianSources) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> uniform(-1, 1);
  std::exponential_distribution<float> exponential(1);
  const int n = 5000;
  Eigen::MatrixXf sources(2, n);
  for (int i = 0; i < n; ++i) {
    sources(0, i) = uniform(rng);                                    // sub-Gaussian
    sources(1, i) = (uniform(rng) > 0 ? 1 : -1) * exponential(rng);  // Laplacian
  }
  Eigen::Matrix2f mixing;
  mixing << 1.0f, 0.6f, 0.4f, 1.0f;
  const Eigen::MatrixXf mixed = mixing * sources;
  FastIcaOptions options;
  options.components = 2;
  const FastIcaResult result = fastIca(mixed, options);
  EXPECT_TRUE(result.converged);
  // unmixing * mixing is a scaled permutation: one dominant entry per row.
  const Eigen::Matrix2f product = result.unmixing * mixing;
  for (int r = 0; r < 2; ++r) {
    const float a = std::abs(product(r, 0)), b = std::abs(product(r, 1));
    EXPECT_GT(std::max(a, b), 10 * std::min(a, b)) << product;
  }
  EXPECT_THROW(fastIca(mixed.leftCols(1), options), SmartError);  // fewer samples than dims
}

IcaFilters smallFilters() {
  IcaFilters f;
  f.patch_size = 3;
  f.unmixing = Eigen::MatrixXf::Random(2, f.patchDimension());
  f.mean = Eigen::VectorXf::Random(f.patchDimension());
  f.response_scale = 2.5;
  f.trained_on = "unit test";
  return f;
}

class IcaFilterFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("smart_ica_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string errorOf(const fs::path& file) {
    try {
      readIcaFilters(file);
    } catch (const SmartError& e) {
      return e.what();
    }
    return "no error";
  }
  std::string text(const fs::path& file) {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void write(const fs::path& file, const std::string& content) { std::ofstream(file) << content; }
  fs::path dir_;
};

TEST_F(IcaFilterFile, RoundTrips) {
  const IcaFilters f = smallFilters();
  writeIcaFilters(dir_ / "f.json", f);
  const IcaFilters g = readIcaFilters(dir_ / "f.json");
  EXPECT_EQ(g.patch_size, 3);
  EXPECT_EQ(g.trained_on, "unit test");
  EXPECT_DOUBLE_EQ(g.response_scale, 2.5);
  EXPECT_EQ((g.unmixing - f.unmixing).cwiseAbs().maxCoeff(), 0.0f);
  EXPECT_EQ((g.mean - f.mean).cwiseAbs().maxCoeff(), 0.0f);
}

TEST_F(IcaFilterFile, RefusesMissingCorruptEditedAndOtherVersions) {
  EXPECT_NE(errorOf(dir_ / "absent.json").find("not found"), std::string::npos);
  write(dir_ / "garbage.json", "\x89PNG not json");
  EXPECT_NE(errorOf(dir_ / "garbage.json").find("invalid JSON at byte"), std::string::npos);
  write(dir_ / "other.json", R"({"format":"something-else","version":1})");
  EXPECT_NE(errorOf(dir_ / "other.json").find("\"format\""), std::string::npos);

  writeIcaFilters(dir_ / "f.json", smallFilters());
  const std::string good = text(dir_ / "f.json");
  std::string version2 = good;
  version2.replace(version2.find("\"version\": 1"), 12, "\"version\": 2");
  write(dir_ / "v2.json", version2);
  EXPECT_NE(errorOf(dir_ / "v2.json").find("version 2"), std::string::npos);

  std::string edited = good;
  edited.replace(edited.find("\"response_scale\": 2.5"), 21, "\"response_scale\": 3.5");
  write(dir_ / "edited.json", edited);
  EXPECT_NE(errorOf(dir_ / "edited.json").find("checksum mismatch"), std::string::npos);

  write(dir_ / "truncated.json", good.substr(0, good.size() / 2));
  EXPECT_NE(errorOf(dir_ / "truncated.json").find("invalid JSON"), std::string::npos);
  // Every message is one line naming the file.
  for (const char* name :
       {"absent.json", "garbage.json", "v2.json", "edited.json", "truncated.json"}) {
    const std::string message = errorOf(dir_ / name);
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

// A filter file that passes the format and checksum checks but holds a bad number: refused where
// it is read, naming the field (it used to crash smart train in ScanPath::patch).
TEST_F(IcaFilterFile, RefusesNumbersThatAreNotFiniteOrOutOfRangeEvenWithAValidChecksum) {
  writeIcaFilters(dir_ / "f.json", smallFilters());
  const nlohmann::json good = nlohmann::json::parse(text(dir_ / "f.json"));
  const auto writeEdited = [&](const std::string& name, const auto& edit) {
    nlohmann::json file = good;
    edit(file["filters"]);
    file["checksum_fnv1a64"] = icaFilterChecksum(file["filters"].dump());
    write(dir_ / name, file.dump(1));
  };
  writeEdited("huge.json", [](nlohmann::json& f) { f["unmixing"][0][0] = 1e39; });
  writeEdited("scale.json", [](nlohmann::json& f) { f["response_scale"] = 1e308; });
  writeEdited("zero_scale.json", [](nlohmann::json& f) { f["response_scale"] = 0.0; });
  writeEdited("mean.json", [](nlohmann::json& f) { f["mean"][3] = -1e300; });
  writeEdited("zeros.json", [](nlohmann::json& f) {
    for (auto& x : f["unmixing"][1]) x = 0.0;
  });
  writeEdited("patch.json", [](nlohmann::json& f) { f["patch_size"] = 3e10; });
  const std::pair<const char*, const char*> cases[] = {
      {"huge.json", "filters.unmixing[0][0] is 1e+39"},
      {"scale.json", "filters.response_scale is 1e+308"},
      {"zero_scale.json", "filters.response_scale is 0"},
      {"mean.json", "filters.mean[3]"},
      {"zeros.json", "filters.unmixing[1] is all zeros"},
      {"patch.json", "filters.patch_size"}};
  for (const auto& [name, expected] : cases) {
    const std::string message = errorOf(dir_ / name);
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_NE(errorOf(dir_).find("is a folder"), std::string::npos) << errorOf(dir_);
  // A number too large for a double is nlohmann's out_of_range, not a parse error: it escaped
  // as a foreign exception (found by the fuzzer, tests/fuzz).
  std::string overflow = text(dir_ / "f.json");
  overflow.replace(overflow.find("\"response_scale\": 2.5"), 21, "\"response_scale\": 9e999");
  write(dir_ / "overflow.json", overflow);
  EXPECT_NE(errorOf(dir_ / "overflow.json").find("overflow.json: not an ICA filter file"),
            std::string::npos)
      << errorOf(dir_ / "overflow.json");
}

TEST_F(IcaFilterFile, BuilderReportsABadFilterFile) {
  write(dir_ / "bad.json", "{}");
  SaliencyParams params;
  params.model = SaliencyModel::IcosIca;
  params.ica_filter_file = dir_ / "bad.json";
  EXPECT_THROW(SaliencyMapBuilder{params}, SmartError);
  params.model = SaliencyModel::Icos;  // models without ICA do not read the file
  EXPECT_NO_THROW(SaliencyMapBuilder{params});
}

TEST(IcaTraining, LearnsFiltersThatPutSmAtAboutOneOnTheTrainingImages) {
  SaliencyParams params;
  params.model = SaliencyModel::Icos;
  SaliencyMapBuilder builder(params);
  std::vector<SaliencyMaps> training;
  for (int cell = 0; cell < 6; ++cell) {
    SaliencyMaps maps;
    builder.compute(test::symmetricAmongClutter(cell).image, maps);
    training.push_back(maps);
  }
  IcaTrainingOptions options;
  options.patch_size = 3;
  options.components = 6;
  options.patches_per_image = 200;
  FastIcaResult diagnostics;
  const IcaFilters filters = trainIcaFilters(training, options, &diagnostics);
  EXPECT_EQ(filters.components(), 6);
  EXPECT_EQ(filters.unmixing.cols(), 4 * 3 * 3);
  // Same data and seed, same filters.
  EXPECT_EQ((trainIcaFilters(training, options).unmixing - filters.unmixing).cwiseAbs().maxCoeff(),
            0.0f);
  // response_scale makes the mean of the per-image maxima 1.
  IcaIntegrator ica(filters);
  double sum = 0;
  cv::Mat sm;
  for (const SaliencyMaps& m : training) {
    ica.apply({&m.intensity, &m.orientation, &m.symmetry, &m.color}, sm);
    double max_value = 0;
    cv::minMaxLoc(sm, nullptr, &max_value);
    sum += max_value;
  }
  EXPECT_NEAR(sum / training.size(), 1.0, 1e-3);
  options.patches_per_image = 1;
  EXPECT_THROW(trainIcaFilters(training, options), SmartError);  // too few patches
}

// Flat images have nothing to learn from: training says so instead of writing filters of zeros
// (which later gave saliency values of 5e12).
TEST(IcaTraining, RefusesFlatTrainingImages) {
  SaliencyParams params;
  params.model = SaliencyModel::Icos;
  SaliencyMapBuilder builder(params);
  std::vector<SaliencyMaps> training(3);
  for (SaliencyMaps& maps : training)
    builder.compute(cv::Mat(96, 128, CV_8UC3, cv::Scalar(90, 120, 150)), maps);
  IcaTrainingOptions options;
  options.patch_size = 3;
  options.components = 6;
  options.patches_per_image = 200;
  try {
    trainIcaFilters(training, options);
    ADD_FAILURE() << "trained filters on flat images";
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find("flat"), std::string::npos) << e.what();
  }
}

TEST(IcaFilters, ShippedDefaultFileLoads) {
  const IcaFilters f = readIcaFilters(defaultIcaFilterFile());
  EXPECT_GT(f.components(), 0);
  EXPECT_EQ(f.unmixing.cols(), f.patchDimension());
  EXPECT_NE(f.trained_on.find("--scenes"), std::string::npos) << f.trained_on;
}

}  // namespace
}  // namespace smart
