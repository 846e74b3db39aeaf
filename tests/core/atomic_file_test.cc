// writeFileAtomically: a failed write leaves the previous file untouched and no temporary behind.
#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "support/run_smart.h"

namespace smart {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, ReplacesContent) {
  const std::filesystem::path dir = test::makeTempDir("atomic");
  writeTextAtomically(dir / "a.txt", "one");
  writeTextAtomically(dir / "a.txt", "two");
  EXPECT_EQ(slurp(dir / "a.txt"), "two");
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, FailureKeepsTheOldFileAndLeavesNoTemporary) {
  const std::filesystem::path dir = test::makeTempDir("atomic");
  writeTextAtomically(dir / "a.txt", "precious");
  EXPECT_THROW(writeFileAtomically(dir / "a.txt",
                                   [](std::ostream& out) {
                                     out << "half";
                                     throw SmartError("disk full");
                                   }),
               SmartError);
  EXPECT_EQ(slurp(dir / "a.txt"), "precious");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(dir);
}

// The writer never replaces what is not a regular file (as root, --out /dev/null used to replace
// the system's /dev/null). The test makes its own nodes: a pipe, and as root a null device.
TEST(AtomicFile, RefusesADeviceAPipeOrAFolderAndSaysWhich) {
  const std::filesystem::path dir = test::makeTempDir("atomic");
  const auto expectRefused = [](const std::filesystem::path& p, const std::string& expected) {
    try {
      writeTextAtomically(p, "x");
      ADD_FAILURE() << "replaced " << p;
    } catch (const SmartError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  expectRefused(dir / "pipe", "pipe: is a pipe");
  EXPECT_TRUE(std::filesystem::is_fifo(dir / "pipe"));
  if (::geteuid() == 0 && ::mknod((dir / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
    expectRefused(dir / "null", "null: is a device");
    EXPECT_TRUE(std::filesystem::is_character_file(dir / "null"));
  }
  std::filesystem::create_directories(dir / "folder.txt");
  expectRefused(dir / "folder.txt", "is a folder");
  EXPECT_TRUE(std::filesystem::is_directory(dir / "folder.txt"));
  // A link to one is refused too, naming what it links to.
  std::filesystem::create_symlink(dir / "pipe", dir / "pipe_link");
  expectRefused(dir / "pipe_link", "links to " + (dir / "pipe").string() + ", a pipe");
  std::filesystem::remove_all(dir);
}

// A symlink is written through: the link stays, the file it names gets the content.
TEST(AtomicFile, WritesThroughASymlinkToItsTarget) {
  const std::filesystem::path dir = test::makeTempDir("atomic");
  std::filesystem::create_directories(dir / "real");
  writeTextAtomically(dir / "real" / "a.txt", "old");
  std::filesystem::create_symlink("real/a.txt", dir / "link.txt");
  writeTextAtomically(dir / "link.txt", "new");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.txt"));
  EXPECT_EQ(slurp(dir / "real" / "a.txt"), "new");
  // A dangling link: the file it names is made.
  std::filesystem::create_symlink("real/b.txt", dir / "dangling.txt");
  writeTextAtomically(dir / "dangling.txt", "made");
  EXPECT_EQ(slurp(dir / "real" / "b.txt"), "made");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "dangling.txt"));
  std::filesystem::remove_all(dir);
}

// What a SIGKILL during a save leaves (.NAME.tmpPID-N of a process that is gone) is removed by
// the next save of the same target; a live process's temporary and other targets' stay.
TEST(AtomicFile, NextSaveRemovesStaleTemporariesOfTheSameTarget) {
  const std::filesystem::path dir = test::makeTempDir("atomic");
  const std::string gone = ".a.txt.tmp2147483000-17";  // above any pid_max: no such process
  const std::string live = ".a.txt.tmp" + std::to_string(::getppid()) + "-5";
  const std::string other = ".b.txt.tmp2147483000-3";
  for (const std::string& name : {gone, live, other}) std::ofstream(dir / name) << "partial";
  writeTextAtomically(dir / "a.txt", "saved");
  EXPECT_FALSE(std::filesystem::exists(dir / gone));
  EXPECT_TRUE(std::filesystem::exists(dir / live));
  EXPECT_TRUE(std::filesystem::exists(dir / other));
  EXPECT_EQ(slurp(dir / "a.txt"), "saved");
  std::filesystem::remove_all(dir);
}

// All or nothing: a folder where the second file should go leaves the first one as it was.
TEST(AtomicFile, ASetOfFilesIsWrittenWholeOrNotAtAll) {
  const std::filesystem::path dir = test::makeTempDir("atomic");
  writeTextAtomically(dir / "left.png", "old left");
  std::filesystem::create_directories(dir / "right.png");
  EXPECT_THROW(writeFilesAtomically({{dir / "left.png", "new left"}, {dir / "right.png", "r"}}),
               SmartError);
  EXPECT_EQ(slurp(dir / "left.png"), "old left");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2) << "no temporary left";
  writeFilesAtomically({{dir / "left.png", "new left"}, {dir / "sub" / "c.json", "c"}});
  EXPECT_EQ(slurp(dir / "left.png"), "new left");
  EXPECT_EQ(slurp(dir / "sub" / "c.json"), "c");
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, OutputChecksComeBeforeTheWork) {
  const std::filesystem::path dir = test::makeTempDir("atomic");
  writeTextAtomically(dir / "plain", "x");
  EXPECT_NO_THROW(checkOutputFile(dir / "new" / "deeper" / "log.jsonl", "--log"));
  EXPECT_FALSE(std::filesystem::exists(dir / "new")) << "a check makes nothing";
  try {
    checkOutputFile(dir / "plain" / "log.jsonl", "--log");
    ADD_FAILURE() << "a file as a folder";
  } catch (const SmartError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a folder"), std::string::npos) << e.what();
  }
  EXPECT_THROW(checkOutputFile(dir, "--log"), SmartError);
  EXPECT_THROW(checkOutputFolder(dir / "plain", "--out"), SmartError);
  EXPECT_NO_THROW(checkOutputFolder(dir, "--out"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smart
