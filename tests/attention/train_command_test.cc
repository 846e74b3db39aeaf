// `smart train` end to end: the memory file is created, trained again, never overwritten when
// bad; --interactive asks per region, shows each in a PNG and trains by the answers.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/image_io.h"
#include "support/run_smart.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

// The children run with the leak check on: `smart train` uses the process's shared EGL context,
// which outlives LeakSanitizer's exit scan (sim/egl_context.h), so Mesa's allocations stay
// attributable to the suppressed driver.
const std::vector<std::string> kChildEnv = {};

std::string scene() { return (projectDataDir() / "scenes" / "table_top.xml").string(); }

// The category counts of `smart train`'s summary: preferred, was, refused, was.
std::array<int, 4> categoryCounts(const std::string& out) {
  std::array<int, 4> n{-1, -1, -1, -1};
  const size_t at = out.find("categories ");
  if (at != std::string::npos)
    std::sscanf(out.c_str() + at, "categories %d preferred (was %d), %d refused (was %d)", &n[0],
                &n[1], &n[2], &n[3]);
  return n;
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(TrainCommand, CreatesThenAddsToTheMemory) {
  const fs::path dir = test::makeTempDir("smart-train");
  const std::string memory = (dir / "memory.art").string();
  auto r = test::runSmart({"train", "--scene", scene(), "--refuse", "mug", "--prefer", "fruit",
                           "--prefer", "bottle", "--memory", memory, "--regions", "6"},
                          kChildEnv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("class \"fruit\": prefer"), std::string::npos) << r.out;
  const auto first = categoryCounts(r.out);
  EXPECT_EQ(first[1], 0);
  EXPECT_EQ(first[3], 0);
  EXPECT_GT(first[0], 0) << r.out;
  ASSERT_TRUE(fs::exists(memory));
  const auto size_first = fs::file_size(memory);

  r = test::runSmart({"train", "--scene", scene(), "--refuse", "book", "--refuse", "box",
                      "--memory", memory, "--regions", "8"},
                     kChildEnv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto second = categoryCounts(r.out);
  EXPECT_EQ(second[1], first[0]) << "the second run starts from the first's memory: " << r.out;
  EXPECT_EQ(second[3], first[2]);
  EXPECT_EQ(second[0], first[0]) << "refusing only: the preferred memory keeps its categories";
  EXPECT_GT(second[2], first[2]) << r.out;
  EXPECT_GT(fs::file_size(memory), size_first);

  r = test::runSmart({"saliency", (dir / "none.png").string(), "--memory", memory}, kChildEnv);
  EXPECT_EQ(r.exit_code, 1);  // (image missing) the option itself is accepted
  fs::remove_all(dir);
}

TEST(TrainCommand, RefusesABadMemoryFileAndLeavesIt) {
  const fs::path dir = test::makeTempDir("smart-train");
  const fs::path memory = dir / "memory.art";
  std::ofstream(memory) << "SMARTMEM but not really a memory file";
  const std::string before = readBytes(memory);
  const auto r = test::runSmart(
      {"train", "--scene", scene(), "--refuse", "mug", "--memory", memory.string()}, kChildEnv);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(memory.string()), std::string::npos) << r.err;
  EXPECT_EQ(readBytes(memory), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
      << "no temporary left";
  fs::remove_all(dir);
}

TEST(TrainCommand, InteractiveAsksPerRegionAndShowsItInAPng) {
  const fs::path dir = test::makeTempDir("smart-train");
  const fs::path memory = dir / "memory.art", review = dir / "review";
  const std::string command = "printf 'y\\nn\\nmaybe\\nskip\\n' | '" +
                              std::string(SMART_BINARY_PATH) + "' train --interactive --scene '" +
                              scene() + "' --memory '" + memory.string() + "' --review-dir '" +
                              review.string() + "' --regions 3 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[512];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  ASSERT_EQ(pclose(pipe), 0) << out;
  for (int k = 1; k <= 3; ++k) {
    const fs::path png = review / ("table_top_region" + std::to_string(k) + ".png");
    EXPECT_NE(out.find("shown in " + png.string()), std::string::npos) << out;
    EXPECT_EQ(readColorImage(png).cols, 320);
  }
  EXPECT_NE(out.find("please answer y, n or skip"), std::string::npos) << out;
  EXPECT_NE(out.find("1 preferred, 1 refused, 1 left"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(memory));

  // Standard input closed before an answer: an error, and no memory written.
  fs::remove(memory);
  const auto r = test::runSmart({"train", "--interactive", "--scene", scene(), "--memory",
                                 memory.string(), "--review-dir", review.string()},
                                kChildEnv);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("standard input closed"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(memory));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace smart
