#include "core/atomic_file.h"

#include <unistd.h>

#include <fstream>
#include <random>

#include "core/error.h"

namespace smart {

void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path tmp = dir / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()) +
                              "-" + std::to_string(std::random_device{}()));
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      require(out.good(), "cannot write " + path.string() + ": cannot create " + tmp.string());
      write(out);
      out.flush();
      require(out.good(), "cannot write " + path.string() + ": write failed");
    }
    fs::rename(tmp, path, ec);
    require(!ec, "cannot write " + path.string() + ": rename failed: " + ec.message());
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

void writeTextAtomically(const std::filesystem::path& path, std::string_view text) {
  writeFileAtomically(path, [&](std::ostream& out) { out.write(text.data(), text.size()); });
}

}  // namespace smart
