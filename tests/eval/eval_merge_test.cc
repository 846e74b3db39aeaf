// `smart eval vergence|table1|table2|popout --shard K/N` and `smart eval merge`: the parts of a
// split evaluation merge into exactly what one process writes over the whole work (all numbers but
// wall times), and parts that do not belong together are refused in one line naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/image_io.h"
#include "support/run_smart.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

std::string sceneFile(const std::string& name) {
  return (projectDataDir() / "scenes" / (name + ".xml")).string();
}

// Three hand-made scenes, two fixations each: a small work with a part of two scenes and one of
// one.
std::vector<std::string> vergence(const std::string& out, const std::vector<std::string>& more) {
  std::vector<std::string> args = {"eval",         "vergence",
                                   "--scene",      sceneFile("near_far"),
                                   "--scene",      sceneFile("table_top"),
                                   "--scene",      sceneFile("occlusion"),
                                   "--fixations",  "2",
                                   "--max-frames", "80",
                                   "--out",        out};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// summary.json without what wall-clock time decides.
nlohmann::json withoutWallTimes(const fs::path& file) {
  nlohmann::json j = nlohmann::json::parse(std::ifstream(file));
  j.erase("wall_s");
  j.erase("frames_per_wall_s");
  j.erase("ms_per_stage");
  return j;
}

// results.md without its lines of wall-clock figures.
std::string tableWithoutWallTimes(const fs::path& file) {
  std::istringstream in(test::readFileBytes(file.string()));
  std::string line, kept;
  while (std::getline(in, line))
    if (line.find("wall") == std::string::npos &&
        line.find("ms per control frame") == std::string::npos)
      kept += line + "\n";
  return kept;
}

class EvalMerge : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTempDir("eval-merge"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  std::string dir_;
};

TEST_F(EvalMerge, PartsMergeIntoWhatOneProcessWrites) {
  const auto whole = test::runSmart(vergence(path("whole"), {}));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  for (const std::string k : {"0", "1"}) {
    const auto part = test::runSmart(vergence(path("part" + k), {"--shard", k + "/2"}));
    ASSERT_EQ(part.exit_code, 0) << part.err;
    EXPECT_NE(part.out.find("vergence-part-" + k + "-of-2.json"), std::string::npos) << part.out;
    EXPECT_FALSE(fs::exists(path("part" + k) + "/summary.json")) << "a part writes its part only";
  }
  // Parts given as files, in any order, or as the folders holding them.
  const auto merged = test::runSmart({"eval", "merge", path("merged"),
                                      path("part1") + "/vergence-part-1-of-2.json", path("part0")});
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  const nlohmann::json one = withoutWallTimes(path("whole") + "/summary.json");
  EXPECT_EQ(one["scenes"], 3);
  EXPECT_GT(one["fixations"].get<int>(), 0);
  EXPECT_EQ(withoutWallTimes(path("merged") + "/summary.json"), one);
  EXPECT_EQ(tableWithoutWallTimes(path("merged") + "/results.md"),
            tableWithoutWallTimes(path("whole") + "/results.md"));
  for (const char* plot :
       {"vergence_error_cards.png", "depth_estimated_vs_true.png", "convergence_time.png"})
    EXPECT_TRUE(fs::exists(path("merged") + "/" + plot)) << plot;
  // --jobs runs the parts as child processes and merges them: the same result again.
  const auto jobs = test::runSmart(vergence(path("jobs"), {"--jobs", "2"}));
  ASSERT_EQ(jobs.exit_code, 0) << jobs.err;
  EXPECT_EQ(withoutWallTimes(path("jobs") + "/summary.json"), one);
  EXPECT_NE(jobs.err.find("[parts 3/3]"), std::string::npos) << jobs.err;
  EXPECT_TRUE(fs::exists(path("jobs") + "/parts/2/vergence-part-2-of-3.json"));

  // Missing, repeated and foreign parts are refused, nothing written.
  const auto alone = test::runSmart({"eval", "merge", path("m1"), path("part0")});
  EXPECT_NE(alone.exit_code, 0);
  EXPECT_NE(alone.err.find("1 of 2 parts missing: 1/2 (rerun them with --shard)"),
            std::string::npos)
      << alone.err;
  const auto twice =
      test::runSmart({"eval", "merge", path("m2"), path("part0"), path("part0"), path("part1")});
  EXPECT_NE(twice.err.find("part 0/2 is given twice"), std::string::npos) << twice.err;
  const auto other = test::runSmart(vergence(path("other"), {"--shard", "1/2", "--seed", "7"}));
  ASSERT_EQ(other.exit_code, 0) << other.err;
  const auto foreign = test::runSmart({"eval", "merge", path("m3"), path("part0"), path("other")});
  EXPECT_NE(foreign.err.find("other/vergence-part-1-of-2.json: another work than"),
            std::string::npos)
      << foreign.err;
  EXPECT_NE(foreign.err.find("/work/seed"), std::string::npos) << foreign.err;
  std::ofstream(path("cut.json"))
      << test::readFileBytes(path("part1") + "/vergence-part-1-of-2.json").substr(0, 100);
  const auto cut = test::runSmart({"eval", "merge", path("m4"), path("part0"), path("cut.json")});
  // A part whose work lists no scenes' names is malformed too, named by its file.
  {
    nlohmann::json j =
        nlohmann::json::parse(test::readFileBytes(path("part1") + "/vergence-part-1-of-2.json"));
    j["work"]["scenes"] = 3;
    std::ofstream(path("noscenes.json")) << j.dump();
  }
  const auto noscenes =
      test::runSmart({"eval", "merge", path("m5"), path("part0"), path("noscenes.json")});
  EXPECT_NE(noscenes.err.find("noscenes.json: malformed partial result"), std::string::npos)
      << noscenes.err;
  EXPECT_NE(cut.err.find("cut.json: malformed partial result"), std::string::npos) << cut.err;
  for (const auto* r : {&alone, &twice, &foreign, &cut, &noscenes}) {
    EXPECT_NE(r->exit_code, 0);
    EXPECT_EQ(std::count(r->err.begin(), r->err.end(), '\n'), 1) << r->err;
  }
  for (const char* m : {"m1", "m2", "m3", "m4", "m5"})
    EXPECT_FALSE(fs::exists(path(m) + "/summary.json"));
}

// table1, table2 and popout: their parts merge into the bytes one process writes (popout.json
// and popout.md but their wall times), the figures included; --jobs gives the same.
struct PaperEval {
  std::string name;
  std::vector<std::string> args;   // the evaluation and its small work
  std::vector<std::string> files;  // what it writes into --out
  int parts;
};

nlohmann::json jsonWithoutWallTimes(const fs::path& file) {
  nlohmann::json j = nlohmann::json::parse(std::ifstream(file));
  for (const char* condition : {"with_depth_term", "without_depth_term"})
    if (j.contains(condition)) j[condition].erase("wall_s");
  return j;
}

TEST_F(EvalMerge, PaperEvaluationsMergeIntoWhatOneProcessWrites) {
  const std::vector<PaperEval> evals = {
      {"table1",
       {"eval", "table1", "--images", "3"},
       {"table1.json", "table1.md", "fig11_scan_paths.png"},
       2},
      {"table2",
       {"eval", "table2", "--train", "3", "--test", "5"},
       {"table2.json", "table2.md", "fig12_training.png", "fig13_preferred_target.png"},
       3},
      {"popout",
       {"eval", "popout", "--scenes", "3", "--fixations", "2"},
       {"popout.json", "popout.md", "fig14_stereo_saliency.png"},
       2}};
  for (const PaperEval& e : evals) {
    SCOPED_TRACE(e.name);
    auto with = [&](const std::vector<std::string>& more) {
      std::vector<std::string> args = e.args;
      args.insert(args.end(), more.begin(), more.end());
      return args;
    };
    const std::string whole = path(e.name + "-whole");
    const auto one = test::runSmart(with({"--out", whole}));
    ASSERT_EQ(one.exit_code, 0) << one.err;
    std::vector<std::string> merge = {"eval", "merge", path(e.name + "-merged")};
    for (int k = e.parts - 1; k >= 0; --k) {  // given in any order
      const std::string dir = path(e.name + "-part" + std::to_string(k));
      const std::string shard = std::to_string(k) + "/" + std::to_string(e.parts);
      const auto part = test::runSmart(with({"--out", dir, "--shard", shard}));
      ASSERT_EQ(part.exit_code, 0) << part.err;
      EXPECT_FALSE(fs::exists(dir + "/" + e.files.front())) << "a part writes its part only";
      merge.push_back(dir);
    }
    const auto merged = test::runSmart(merge);
    ASSERT_EQ(merged.exit_code, 0) << merged.err;
    std::vector<std::string> outs = {e.name + "-merged"};
    if (e.name == "table1") {  // --jobs is the same code for every evaluation: once, cheaply
      const auto jobs = test::runSmart(with({"--out", path(e.name + "-jobs"), "--jobs", "2"}));
      ASSERT_EQ(jobs.exit_code, 0) << jobs.err;
      EXPECT_EQ(jobs.out, merged.out) << "both print the merged result";
      outs.push_back(e.name + "-jobs");
    }
    for (const std::string& out : outs)
      for (const std::string& f : e.files) {
        const fs::path a = fs::path(whole) / f, b = fs::path(path(out)) / f;
        if (f == "popout.json")
          EXPECT_EQ(jsonWithoutWallTimes(b), jsonWithoutWallTimes(a)) << out;
        else if (f == "popout.md")
          EXPECT_EQ(tableWithoutWallTimes(b), tableWithoutWallTimes(a)) << out;
        else
          EXPECT_EQ(test::readFileBytes(b.string()), test::readFileBytes(a.string()))
              << out << "/" << f << " differs from the single process's";
      }
  }
  // Parts of different evaluations, or of another training, do not merge.
  const auto mixed =
      test::runSmart({"eval", "merge", path("mixed"), path("table1-part0"), path("popout-part1")});
  EXPECT_NE(mixed.err.find("popout-part-1-of-2.json: a part of smart eval popout, not of smart "
                           "eval table1"),
            std::string::npos)
      << mixed.err;
  const auto other = test::runSmart({"eval", "table2", "--train", "2", "--test", "5", "--shard",
                                     "1/3", "--out", path("table2-other")});
  ASSERT_EQ(other.exit_code, 0) << other.err;
  const auto foreign = test::runSmart({"eval", "merge", path("foreign"), path("table2-part0"),
                                       path("table2-other"), path("table2-part2")});
  EXPECT_NE(foreign.err.find("another work than"), std::string::npos) << foreign.err;
  EXPECT_NE(foreign.err.find("/work/train"), std::string::npos) << foreign.err;
  // A figure that is not the one the part recorded is refused by name.
  std::ofstream(path("table1-part0") + "/fig11_scan_paths.png") << "not the figure";
  const auto figure =
      test::runSmart({"eval", "merge", path("figure"), path("table1-part0"), path("table1-part1")});
  EXPECT_NE(figure.err.find("fig11_scan_paths.png: not the figure part 0/2 wrote"),
            std::string::npos)
      << figure.err;
  for (const auto* r : {&mixed, &foreign, &figure}) {
    EXPECT_NE(r->exit_code, 0);
    EXPECT_EQ(std::count(r->err.begin(), r->err.end(), '\n'), 1) << r->err;
  }
  EXPECT_FALSE(fs::exists(path("figure") + "/table1.json"));
}

TEST_F(EvalMerge, BadShardsGiveOneLine) {
  for (const auto& [shard, expected] :
       std::vector<std::pair<std::string, std::string>>{{"3/2", "K must be in [0, 1]"},
                                                        {"0/0", "N must be in [1, 100000]"},
                                                        {"1", "expected K/N"},
                                                        {"-1/2", "K must be in [0, 1]"}}) {
    const auto r = test::runSmart(vergence(path("bad"), {"--shard", shard}));
    EXPECT_NE(r.exit_code, 0) << shard;
    EXPECT_NE(r.err.find(expected), std::string::npos) << shard << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(path("bad")));
  const auto both = test::runSmart(vergence(path("bad"), {"--shard", "0/2", "--jobs", "2"}));
  EXPECT_NE(both.err.find("--jobs runs every part itself: not with --shard"), std::string::npos)
      << both.err;
  // A part that fails is named with the last line of its log.
  std::ofstream(path("bad.yml")) << "%YAML:1.0\nnot: a calibration\n";
  const auto failing =
      test::runSmart(vergence(path("failing"), {"--jobs", "2", "--calibration", path("bad.yml")}));
  EXPECT_NE(failing.exit_code, 0);
  EXPECT_NE(failing.err.find("3 of 3 parts failed, logs in"), std::string::npos) << failing.err;
  EXPECT_NE(failing.err.find("bad.yml"), std::string::npos) << "the part's own error";
  EXPECT_FALSE(fs::exists(path("failing") + "/summary.json"));
}

}  // namespace
}  // namespace smart
