#include "support/scene_files.h"

#include <fstream>

#include "core/image_io.h"
#include "sim/scene_generator.h"

namespace smart::test {

std::filesystem::path writeSceneWithHead(const std::filesystem::path& dir, const std::string& name,
                                         const std::string& body, const std::string& assets) {
  const std::filesystem::path path = dir / name;
  std::ofstream out(path);
  out << "<mujoco model=\"test\">\n  <include file=\"" << headIncludePathFor(path, headModelFile())
      << "\"/>\n  <asset>" << assets << "</asset>\n  <worldbody>\n" << body
      << "\n  </worldbody>\n</mujoco>\n";
  return path;
}

}  // namespace smart::test
