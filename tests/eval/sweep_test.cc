// `smart sweep --grid FILE`: the grid expands into items with ids that depend on their settings
// only, bad grids are refused in one line naming the key, and a sweep run whole, resumed, or as
// --shard parts merged by `smart eval merge` gives the same tables.
#include "eval/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/error.h"
#include "support/run_smart.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTempDir("sweep"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  std::string dir_;
};

TEST_F(Sweep, GridExpandsInAFixedOrderWithIdsFromTheSettingsAlone) {
  write("fast.json", R"({"vergence": {"landmark": {"tau_m": 0.8}}})");
  const SweepGrid g = readSweepGrid(write("grid.json", R"(// comments are allowed
    {"eval": ["vergence", "--scenes", "2"],
     "grid": {"config": ["", "fast.json"], "camera": ["ideal", "typical"],
              "set": {"saliency.scan_path.ior_radius_fraction": [0.15, 0.2]}, "seed": [1, 2]}})"));
  EXPECT_EQ(g.eval, "vergence");
  EXPECT_EQ(g.eval_args, (std::vector<std::string>{"--scenes", "2"}));
  ASSERT_EQ(g.items.size(), 2u * 2 * 2 * 2);
  // Seeds innermost: items 0 and 1 are one configuration (one row), 2 the next.
  EXPECT_EQ(g.items[0].configuration, g.items[1].configuration);
  EXPECT_NE(g.items[1].configuration, g.items[2].configuration);
  EXPECT_EQ(g.items[1].flags, (std::vector<std::string>{"--camera", "ideal", "--seed", "2"}));
  EXPECT_EQ(g.items[0].config["saliency"]["scan_path"]["ior_radius_fraction"], 0.15);
  EXPECT_EQ(g.items[15].config["vergence"]["landmark"]["tau_m"], 0.8) << "the file's key";
  EXPECT_EQ(g.items[15].config["saliency"]["scan_path"]["ior_radius_fraction"], 0.2);
  EXPECT_EQ(g.columns.front(), "/cards/vergence_error_median_deg") << "vergence's defaults";
  std::set<std::string> ids;
  for (const SweepItem& i : g.items) ids.insert(i.id);
  EXPECT_EQ(ids.size(), g.items.size());
  // The same item in a grid listed in another order, with more values, has the same id.
  const SweepGrid other = readSweepGrid(write("other.json", R"(
    {"eval": ["vergence", "--scenes", "2"],
     "grid": {"seed": [3, 2, 1], "camera": ["harsh", "typical", "ideal"], "config": ["fast.json", ""],
              "set": {"saliency.scan_path.ior_radius_fraction": [0.2, 0.15]}}})"));
  for (const SweepItem& item : g.items) {
    const auto same = std::find_if(other.items.begin(), other.items.end(),
                                   [&](const SweepItem& o) { return o.settings == item.settings; });
    ASSERT_NE(same, other.items.end()) << item.id;
    EXPECT_EQ(same->id, item.id);
    EXPECT_EQ(same->configuration, item.configuration);
  }
  // No grid at all: the evaluation once, with the defaults.
  const SweepGrid one = readSweepGrid(write("one.json", R"({"eval": ["popout"]})"));
  ASSERT_EQ(one.items.size(), 1u);
  EXPECT_TRUE(one.items[0].flags.empty());
  EXPECT_TRUE(one.items[0].id.starts_with("defaults-")) << one.items[0].id;
}

TEST_F(Sweep, BadGridsAreRefusedInOneLineNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[1, 2]", "a grid is a JSON object"},
      {R"({"eval": ["vergence"], "grid": {"seed": [1, -2]}})", "grid.seed[1] is -2"},
      {R"({"eval": ["nope"]})", "\"eval\" starts with \"nope\", expected vergence"},
      {R"({"grid": {}})", "\"eval\" must be a list"},
      {R"({"eval": ["table1", "--out", "x"]})", "\"eval\" holds --out: the sweep sets it"},
      {R"({"eval": ["table1", "--seed=3"], "grid": {"seed": [1]}})", "\"eval\" holds --seed"},
      {R"({"eval": ["table1"], "grid": {"camera": []}})",
       "\"grid.camera\" must be a non-empty list"},
      {R"({"eval": ["table1"], "grid": {"set": {"vergence.nokey": [1]}}})",
       "key vergence.nokey: unknown key"},
      {R"({"eval": ["table1"], "grid": {"set": {"vergence.landmark.tau_m": [-1]}}})",
       "vergence.landmark.tau_m: expected a number"},
      {R"({"eval": ["table1"], "grid": {"config": ["missing.json"]}})", "grid.config[0]: "},
      {R"({"eval": ["table1"], "grid": {"seed": [1, 1]}})", "items 0 and 1 are the same"},
      {R"({"eval": ["table1"], "grids": {}})", "unknown key \"grids\""},
      {R"({"eval": ["table1"], "columns": ["fixations"]})", "columns holds \"fixations\""},
      {R"({"eval": ["table1"], "grid": {"seed": [1])", "not a JSON grid (byte"}};
  for (const auto& [text, expected] : cases) {
    const std::string file = write("bad.json", text);
    try {
      readSweepGrid(file);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const SmartError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.starts_with(file)) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << text << ": " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  const auto r = test::runSmart({"sweep", "--grid", path("bad.json"), "--out", path("o")});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(path("o")));
}

TEST_F(Sweep, RunsWholeResumedOrAsPartsIntoTheSameTables) {
  const std::string grid = write("grid.json", R"(
    {"eval": ["table1", "--images", "1", "--model", "ico"],
     "grid": {"set": {"saliency.scan_path.ior_radius_fraction": [0.15, 0.2]}, "seed": [1, 2]},
     "columns": ["/models/ico/percent", "/models/ico/within_4px/percent", "/no/such/key"]})");
  const auto list = test::runSmart({"sweep", "--grid", grid, "--list"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_EQ(std::count(list.out.begin(), list.out.end(), '\n'), 4) << list.out;
  EXPECT_NE(list.out.find("smart eval table1 --images 1 --model ico --config"), std::string::npos);
  const auto whole =
      test::runSmart({"sweep", "--grid", grid, "--out", path("whole"), "--jobs", "2"});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_NE(whole.out.find("over 2 configurations, 4 runs"), std::string::npos) << whole.out;
  EXPECT_NE(whole.out.find("| n/a |"), std::string::npos) << "a column the result lacks";
  for (const char* f : {"sweep.md", "sweep.csv", "sweep_items.csv", "sweep.png"})
    EXPECT_TRUE(fs::exists(path("whole") + "/" + f)) << f;
  // Run again: every item is kept, the tables are the same.
  const std::string md = test::readFileBytes(path("whole") + "/sweep.md");
  const auto again = test::runSmart({"sweep", "--grid", grid, "--out", path("whole")});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("4 items (0 to run"), std::string::npos) << again.err;
  EXPECT_EQ(test::readFileBytes(path("whole") + "/sweep.md"), md);
  // Two parts and their merge.
  std::vector<std::string> merge = {"eval", "merge", path("merged")};
  for (const std::string k : {"0", "1"}) {
    const auto part =
        test::runSmart({"sweep", "--grid", grid, "--shard", k + "/2", "--out", path("part" + k)});
    ASSERT_EQ(part.exit_code, 0) << part.err;
    merge.push_back(path("part" + k));
  }
  const auto merged = test::runSmart(merge);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  for (const char* f : {"sweep.md", "sweep.csv", "sweep_items.csv"})
    EXPECT_EQ(test::readFileBytes(path("merged") + "/" + f),
              test::readFileBytes(path("whole") + "/" + f))
        << f;
  const auto missing = test::runSmart({"eval", "merge", path("m2"), path("part1")});
  EXPECT_NE(missing.err.find("1 of 2 parts missing: 0/2"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace smart
