// SmartConfig: every key missing keeps its default; a file's values reach the parameter structs;
// an unknown key, a wrong type, a value out of range or a file that is not JSON is refused with
// one line naming the file and the key; what is written (plain or described) reads back the same.
#include "config/smart_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/image_io.h"
#include "support/run_smart.h"

namespace smart {
namespace {

using nlohmann::json;

std::string errorOf(const json& j) {
  try {
    configFromJson(j, "my.json");
  } catch (const SmartError& e) {
    return e.what();
  }
  return "";
}

TEST(SmartConfig, AnEmptyFileIsEveryDefault) {
  const SmartConfig c = configFromJson(json::object(), "empty");
  EXPECT_EQ(configJson(c), configJson(SmartConfig{}));
  EXPECT_EQ(c.camera.width, 320);
  EXPECT_EQ(c.head.baseline_m, 0.12);
  EXPECT_EQ(c.vergence.neck.stall_pans_deg, NeckParams{}.stall_pans_deg);
}

TEST(SmartConfig, ValuesReachTheirStructs) {
  const json j = json::parse(R"({
    "saliency": {"model": "icos", "scan_path": {"ior_shape": "proto-object"}},
    "memory": {"art": {"vigilance": 0.9}},
    "vergence": {"convergence": {"horizontal_deg": 0.05},
                 "acceptance": {"rim_share": "inf"},
                 "neck": {"stall_pans_deg": [0, 30]},
                 "landmark": {"blob": {"min_area_px": 40}}}})");
  const SmartConfig c = configFromJson(j, "t");
  EXPECT_EQ(c.saliency.model, SaliencyModel::Icos);
  EXPECT_EQ(c.saliency.scan_path.ior_shape, IorShape::ProtoObject);
  EXPECT_EQ(c.memory.art.vigilance, 0.9);
  EXPECT_EQ(c.vergence.convergence.horizontal_deg, 0.05);
  EXPECT_TRUE(std::isinf(c.vergence.acceptance.rim_share));
  EXPECT_EQ(c.vergence.neck.stall_pans_deg, (std::vector<double>{0, 30}));
  EXPECT_EQ(c.vergence.landmark.blob.min_area_px, 40);
  EXPECT_EQ(c.vergence.tracker.blob.min_area_px, BlobParams{}.min_area_px) << "another section";
}

TEST(SmartConfig, BadValuesAreRefusedNamingTheFileAndTheKey) {
  EXPECT_EQ(errorOf(json::parse(R"({"vergence": {"neck": {"stalled_framez": 3}}})")),
            "my.json: key vergence.neck.stalled_framez: unknown key");
  EXPECT_EQ(errorOf(json::parse(R"({"cameras": {}})")), "my.json: key cameras: unknown key");
  EXPECT_EQ(errorOf(json::parse(R"({"memory": {"art": {"vigilance": 5}}})")),
            "my.json: key memory.art.vigilance: expected a number from 0 to 1, got 5");
  EXPECT_EQ(errorOf(json::parse(R"({"camera": {"width": "wide"}})")),
            "my.json: key camera.width: expected an integer from 16 to 4096, got \"wide\"");
  EXPECT_EQ(errorOf(json::parse(R"({"camera": {"width": 320.5}})")),
            "my.json: key camera.width: expected an integer from 16 to 4096, got 320.5");
  EXPECT_EQ(errorOf(json::parse(R"({"saliency": {"model": "itti"}})")),
            "my.json: key saliency.model: expected one of ico, icos, icos-ica, got \"itti\"");
  EXPECT_EQ(errorOf(json::parse(R"({"vergence": {"aim": 3}})")),
            "my.json: key vergence.aim: expected a section (an object), got 3");
  EXPECT_EQ(
      errorOf(json::parse(R"({"vergence": {"acceptance": {"min_ncc": "inf"}}})")),
      "my.json: key vergence.acceptance.min_ncc: expected a number from -1 to 1, got \"inf\"");
  EXPECT_EQ(errorOf(json::parse(R"({"vergence": {"neck": {"stall_pans_deg": [0, 400]}}})")),
            "my.json: key vergence.neck.stall_pans_deg: expected a list of numbers from -180 to "
            "180, got 400 in it");
  EXPECT_EQ(errorOf(json::parse("[1, 2]")), "my.json: the top level must be an object of sections");
}

TEST(SmartConfig, TheDescriptionAndThePlainJsonReadBackTheSame) {
  SmartConfig c;
  c.vergence.neck.search_max_speed_rad_s = INFINITY;
  c.saliency.model = SaliencyModel::Ico;
  c.ica_training.seed = 77;
  const std::string dir = test::makeTempDir("config-test");
  const std::filesystem::path described = std::filesystem::path(dir) / "described.json";
  std::ofstream(described) << describeConfig(c);
  EXPECT_EQ(configJson(loadConfig(described)), configJson(c));
  EXPECT_EQ(configJson(configFromJson(configJson(c), "plain")), configJson(c));
  EXPECT_NE(describeConfig(c).find("// rho of Eq. 3"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(SmartConfig, AFileThatIsNotJsonIsRefusedWithWhere) {
  const std::string dir = test::makeTempDir("config-test");
  const std::filesystem::path bad = std::filesystem::path(dir) / "bad.json";
  std::ofstream(bad) << "{\"camera\": {\"width\": 320,}}";
  try {
    loadConfig(bad);
    FAIL() << "accepted";
  } catch (const SmartError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(bad.string() + ": not a JSON configuration (byte ", 0),
              0u)
        << e.what();
  }
  EXPECT_THROW(loadConfig(std::filesystem::path(dir) / "missing.json"), SmartError);
  // A number too large for a double: nlohmann's out_of_range, which escaped as a foreign
  // exception (found by the fuzzer, tests/fuzz).
  const std::filesystem::path huge = std::filesystem::path(dir) / "huge.json";
  std::ofstream(huge) << "{\"camera\": {\"width\": 1e871}}";
  try {
    loadConfig(huge);
    FAIL() << "accepted";
  } catch (const SmartError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(huge.string() + ": not a JSON configuration", 0), 0u)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(SmartConfigCommand, PrintsEveryKeyAndRefusesABadFile) {
  const auto printed = test::runSmart({"config", "--json"});
  ASSERT_EQ(printed.exit_code, 0) << printed.err;
  EXPECT_EQ(json::parse(printed.out), configJson(SmartConfig{}));
  const std::string dir = test::makeTempDir("config-cli");
  const std::string file = dir + "/c.json";
  std::ofstream(file) << R"({"vergence": {"ior": {"rejected_s": -1}}})";
  for (const char* command : {"config", "run", "saliency"}) {
    std::vector<std::string> args = {command, "--config", file};
    if (std::string(command) == "run")
      args.insert(args.end(), {"--scene", (projectDataDir() / "scenes/near_far.xml").string()});
    if (std::string(command) == "saliency")
      args.push_back((projectDataDir() / "tests/data/coffee.png").string());
    const auto r = test::runSmart(args);
    EXPECT_EQ(r.exit_code, 1) << command;
    EXPECT_EQ(r.err, "smart: error: " + file +
                         ": key vergence.ior.rejected_s: expected a number from 0 to inf, got -1\n")
        << command;
  }
  std::filesystem::remove_all(dir);
}

// A configuration reaches the stages: the scan path's IOR radius from the file, and a flag given
// on the command line overrides the file.
TEST(SmartConfigCommand, TheFileReachesTheStagesAndFlagsOverrideIt) {
  const std::string dir = test::makeTempDir("config-cli");
  const std::string file = dir + "/c.json";
  std::ofstream(file)
      << R"({"saliency": {"model": "ico", "scan_path": {"ior_radius_fraction": 0.25}}})";
  const std::string image = (projectDataDir() / "tests/data/coffee.png").string();
  const auto plain = test::runSmart({"saliency", image, "--regions", "1"});
  const auto configured = test::runSmart({"saliency", image, "--regions", "1", "--config", file});
  const auto flagged =
      test::runSmart({"saliency", image, "--regions", "1", "--config", file, "--model", "icos"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(configured.exit_code, 0) << configured.err;
  ASSERT_EQ(flagged.exit_code, 0) << flagged.err;
  const json p = json::parse(plain.out), c = json::parse(configured.out),
             f = json::parse(flagged.out);
  EXPECT_EQ(p["model"], "icos-ica");
  EXPECT_EQ(c["model"], "ico");
  EXPECT_EQ(f["model"], "icos") << "the flag wins";
  const double r_plain = p["regions"][0]["radius"], r_config = c["regions"][0]["radius"];
  EXPECT_NEAR(r_config / r_plain, 0.25 / (1.0 / 6.0), 0.02);
  std::filesystem::remove_all(dir);
}

// What an evaluation ran with is in its own output: summary.json's config is the file's,
// defaults filled in, and reads back as the same configuration.
TEST(SmartConfigCommand, EvalVergenceRecordsItsConfiguration) {
  const std::string dir = test::makeTempDir("config-eval");
  const std::string file = dir + "/c.json";
  std::ofstream(file) << R"({"vergence": {"convergence": {"max_frames": 30}}})";
  const auto r = test::runSmart(
      {"eval", "vergence", "--scene", (projectDataDir() / "scenes/near_far.xml").string(),
       "--fixations", "1", "--max-frames", "60", "--config", file, "--out", dir + "/out"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir + "/out/summary.json");
  const json summary = json::parse(in);
  ASSERT_TRUE(summary.contains("config"));
  SmartConfig expected;
  expected.vergence.convergence.max_frames = 30;
  EXPECT_EQ(summary["config"], configJson(expected));
  EXPECT_EQ(configJson(configFromJson(summary["config"], "summary.json")), configJson(expected));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart
