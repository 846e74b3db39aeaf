// The closed loop's log on table_top is the one committed in tests/data/table_top_run.jsonl (made
// by `smart run --scene scenes/table_top.xml --fixations 5 --log`, last when a blob track came
// to look around its prediction for a face another covers there, session 27: mug_blue is then
// fixated at 2.12 s where its verge was lost before): the same fixations and rejections, in the
// same order, numbers to 1e-9. A change of
// behaviour fails here, so that it is made on purpose (and the log regenerated with it).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "support/run_smart.h"

namespace smart {
namespace {

using nlohmann::json;

std::vector<json> eventsOf(const std::string& path) {
  std::vector<json> events;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    json j = json::parse(line);
    if (j.value("event", "") == "summary") continue;
    j.erase("scene");  // the path it was given
    events.push_back(j);
  }
  return events;
}

// Equal but for numbers within 1e-9 (relative for large ones); the first difference, or "".
std::string difference(const json& a, const json& b, const std::string& where) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= 1e-9 * std::max(1.0, std::abs(x))
               ? ""
               : where + ": " + a.dump() + " vs " + b.dump();
  }
  if (a.type() != b.type()) return where + ": " + a.dump() + " vs " + b.dump();
  if (a.is_object()) {
    if (a.size() != b.size()) return where + ": keys " + a.dump() + " vs " + b.dump();
    for (const auto& [k, v] : a.items()) {
      if (!b.contains(k)) return where + "." + k + " missing";
      if (auto d = difference(v, b[k], where + "." + k); !d.empty()) return d;
    }
    return "";
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return where + ": " + a.dump() + " vs " + b.dump();
    for (size_t i = 0; i < a.size(); ++i)
      if (auto d = difference(a[i], b[i], where + "[" + std::to_string(i) + "]"); !d.empty())
        return d;
    return "";
  }
  return a == b ? "" : where + ": " + a.dump() + " vs " + b.dump();
}

TEST(FixationLog, TableTopRunsAsTheCommittedLog) {
  const std::string dir = test::makeTempDir("fixation-log");
  const std::string log = dir + "/run.jsonl";
  const auto r =
      test::runSmart({"run", "--scene", (projectDataDir() / "scenes/table_top.xml").string(),
                      "--fixations", "5", "--log", log});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto now = eventsOf(log);
  const auto committed = eventsOf((projectDataDir() / "tests/data/table_top_run.jsonl").string());
  ASSERT_GE(committed.size(), 5u);
  int fixations = 0;
  for (size_t i = 0; i < std::min(now.size(), committed.size()); ++i) {
    fixations += committed[i]["event"] == "fixation";
    const std::string d = difference(now[i], committed[i], "event " + std::to_string(i));
    ASSERT_EQ(d, "") << "the loop's behaviour changed";
  }
  EXPECT_EQ(now.size(), committed.size());
  EXPECT_EQ(fixations, 5);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart
