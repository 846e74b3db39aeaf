#include "core/file_read.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "core/error.h"

namespace smart {

std::string readFileBytes(const std::filesystem::path& path, std::string_view what,
                          std::size_t max_bytes) {
  namespace fs = std::filesystem;
  const std::string name = path.string();
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  require(fs::exists(status), fmt::format("{}: no such {} (file not found)", name, what));
  require(!fs::is_directory(status), fmt::format("{}: is a folder, expected a {}", name, what));
  require(
      fs::is_regular_file(status),
      fmt::format("{}: not a regular file (a device, socket or pipe), expected a {}", name, what));
  const std::uintmax_t size = fs::file_size(path, ec);
  require(!ec, fmt::format("{}: cannot read the {}: {}", name, what, ec.message()));
  require(size <= max_bytes, fmt::format("{}: {} bytes, larger than a {} can be ({} bytes)", name,
                                         size, what, max_bytes));
  std::ifstream in(path, std::ios::binary);
  require(in.good(), fmt::format("{}: cannot open the {}: {}", name, what, std::strerror(errno)));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  require(in.gcount() == static_cast<std::streamsize>(size),
          fmt::format("{}: cannot read the {}: it changed while being read", name, what));
  return bytes;
}

double requireFiniteIn(double value, double lo, double hi, const std::string& where,
                       const std::string& field) {
  if (!std::isfinite(value) || value < lo || value > hi)
    throw SmartError(fmt::format("{}: {} is {}, expected a finite number in [{}, {}]", where, field,
                                 value, lo, hi));
  return value;
}

}  // namespace smart
