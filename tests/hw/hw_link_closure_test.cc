// smart_hw, the serial backend, builds and links without the simulator: this binary links only
// smart_hw (with --no-as-needed, so every shared library in its link closure is recorded) and
// fails when libmujoco, EGL or OpenGL are among the libraries it needs.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "serial_head.h"

namespace smart {
namespace {

// readelf -d's NEEDED entries of this executable (its path: /proc/self/exe would be readelf's).
std::string neededLibraries() {
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(("readelf -d '" + self + "'").c_str(), "r"),
                                          pclose);
  if (!p) return "";
  std::string out;
  std::array<char, 512> line{};
  while (std::fgets(line.data(), line.size(), p.get()))
    if (std::string(line.data()).find("(NEEDED)") != std::string::npos) out += line.data();
  return out;
}

TEST(HwLinkClosure, HasNoSimulator) {
  // A use of the library, so that it is linked for real.
  EXPECT_GT(firmwareJointLimits().upper[0], 0);
  const std::string needed = neededLibraries();
  ASSERT_NE(needed.find("libopencv_core"), std::string::npos) << "readelf gave no NEEDED entries:\n"
                                                              << needed;
  for (const char* lib : {"libmujoco", "libEGL", "libOpenGL", "libGL."})
    EXPECT_EQ(needed.find(lib), std::string::npos) << "smart_hw pulls in " << lib << ":\n"
                                                   << needed;
}

}  // namespace
}  // namespace smart
