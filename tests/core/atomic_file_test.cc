// writeFileAtomically: a failed write leaves the previous file untouched and no temporary behind.
#include "core/atomic_file.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace smart
