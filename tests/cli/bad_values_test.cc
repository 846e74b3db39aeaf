// Values the commands used to accept and should not (issue 30): a count below its bound, a number
// that is not finite, an output that can never be written; each refused before any work, in a
// short message naming the option, with nothing written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "core/image_io.h"
#include "support/run_smart.h"

namespace smart {
namespace {

namespace fs = std::filesystem;

class BadValues : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTempDir("smart-bad-values"); }
  void TearDown() override { fs::remove_all(dir_); }
  // Refused: non-zero exit, the message on stderr, and well before a run could have started.
  void expectRefused(const std::vector<std::string>& args, const std::string& expected) {
    const auto start = std::chrono::steady_clock::now();
    const test::CommandResult r = test::runSmart(args);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_NE(r.exit_code, 0) << r.out;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 300u) << "a short message: " << r.err;
    EXPECT_LT(s, 5.0) << "refused before the work";
  }
  std::string scene() const { return (projectDataDir() / "scenes" / "table_top.xml").string(); }
  fs::path dir_;
};

TEST_F(BadValues, CountsBelowTheirBoundAreRefused) {
  expectRefused({"run", "--scene", scene(), "--fixations", "-3"},
                "--fixations: must be at least 1, got -3");
  expectRefused({"run", "--scene", scene(), "--max-frames", "-1"}, "--max-frames");
  // Not a 309-digit number in the message.
  expectRefused({"eval", "vergence", "--max-frames", "0", "--out", (dir_ / "e").string()},
                "--max-frames: must be at least 1, got 0");
  EXPECT_FALSE(fs::exists(dir_ / "e"));
}

TEST_F(BadValues, NumbersThatAreNotFiniteAreRefused) {
  expectRefused({"scene", "--cards", "nan", "--out", (dir_ / "s.xml").string()},
                "--cards: nan is not a finite number");
  EXPECT_FALSE(fs::exists(dir_ / "s.xml"));
  expectRefused({"stereo", "a.png", "b.png", "--baseline", "inf"},
                "--baseline: inf is not a finite number");
  expectRefused({"render", "--scene", scene(), "--baseline", "1e999", "--out", dir_.string()},
                "--baseline: 1e999 is not a finite number");
}

// smart run --log DIR used to run the whole loop and fail at the end, leaving DIR.partial.
TEST_F(BadValues, AnOutputThatCannotBeWrittenIsRefusedBeforeTheRun) {
  fs::create_directories(dir_ / "logdir");
  expectRefused({"run", "--scene", scene(), "--log", (dir_ / "logdir").string()},
                (dir_ / "logdir").string() + ": is a folder");
  EXPECT_FALSE(fs::exists(dir_ / "logdir.partial"));
  // Not the system's /dev/null: a binary with the bug would replace it. A pipe of our own.
  ASSERT_EQ(::mkfifo((dir_ / "pipe").c_str(), 0600), 0);
  expectRefused({"scene", "--out", (dir_ / "pipe").string()}, "pipe: is a pipe");
  EXPECT_TRUE(fs::is_fifo(dir_ / "pipe"));
  { std::ofstream(dir_ / "file") << "x"; }
  expectRefused({"eval", "vergence", "--out", (dir_ / "file").string()}, "expected a folder");
  expectRefused({"run", "--scene", scene(), "--record", (dir_ / "file" / "rec").string()},
                "is not a folder");
}

}  // namespace
}  // namespace smart
